// The thin wrapper over tinygltf (model.h).

// The TINYGLTF_* configuration comes from liondance_gltf (base/), with the
// program's one tinygltf implementation.
#include <tiny_gltf.h>

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>

#include "liondance/base/confined_path.h"
#include "liondance/base/format.h"
#include "liondance/base/glb_writer.h"
#include "liondance/base/gltf_image.h"
#include "liondance/base/input_error.h"
#include "liondance/offscreen/model.h"

namespace liondance {

namespace {

glm::dmat4 nodeMatrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());
  glm::dmat4 m(1.0);
  if (node.translation.size() == 3)
    m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
  if (node.rotation.size() == 4)  // glTF: [x, y, z, w]
    m = m *
        glm::mat4_cast(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]));
  if (node.scale.size() == 3) m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
  return m;
}

/// What the file-system and image callbacks refused, with the place to name.
struct LoadContext {
  std::filesystem::path folder;  ///< the asset's folder: every file it names stays inside
  std::string pointer, why;      ///< set by a callback that refused
  GltfModelCaps caps;
};

[[noreturn]] void refuse(const std::string& file, const std::string& pointer, const std::string& why) {
  throw InputError(file, pointer, why);
}

/// Reads a whole file of at most kMaxGltfFileBytes; "" in `why` on success.
bool readCapped(const std::string& path, std::vector<unsigned char>& out, std::string& why) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    why = std::string("cannot open the file: ") + std::strerror(errno);
    return false;
  }
  if (S_ISDIR(st.st_mode)) {
    why = "is a directory, not a glTF file";
    return false;
  }
  if (S_ISREG(st.st_mode) && static_cast<std::uint64_t>(st.st_size) > kMaxGltfFileBytes) {
    why = "is " + std::to_string(st.st_size) + " bytes, more than the cap of " +
          std::to_string(kMaxGltfFileBytes) + " bytes";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = std::string("cannot open the file: ") + std::strerror(errno);
    return false;
  }
  out.clear();
  char chunk[65536];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    out.insert(out.end(), chunk, chunk + in.gcount());
    if (out.size() > kMaxGltfFileBytes) {  // not a regular file, or it grew
      why = "holds more than the cap of " + std::to_string(kMaxGltfFileBytes) + " bytes";
      return false;
    }
  }
  if (in.bad()) {
    why = std::string("cannot read the file: ") + std::strerror(errno);
    return false;
  }
  return true;
}

// tinygltf's file callbacks, confined to the asset's folder: tinygltf asks
// for base folder + URI; nothing outside the folder is looked at or opened,
// and nothing is expanded (the default expands ~ and $VARIABLES).
bool fileExists(const std::string& path, void* user) {
  const auto* context = static_cast<const LoadContext*>(user);
  if (context->folder.empty() || !isInside(path, context->folder)) return false;
  std::error_code error;
  return std::filesystem::is_regular_file(path, error);
}
std::string expandFilePath(const std::string& path, void*) { return path; }
bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto* context = static_cast<LoadContext*>(user);
  std::string why;
  if (context->folder.empty()) {
    why = "refused to open " + path + ": a model read from memory may name no file";
  } else if (!isInside(path, context->folder)) {
    why = "refused to open " + path + ": outside the asset's folder";
  } else if (readCapped(path, *out, why)) {
    return true;
  }
  if (context->why.empty()) context->why = why;
  if (err) *err += path + ": " + why + "\n";
  return false;
}
bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "the loader writes no files\n";
  return false;
}

/// tinygltf's stb_image decoder, behind the size caps: the width and height
/// come from the encoded header, before any pixel is allocated.
bool loadImageCapped(tinygltf::Image* image, const int index, std::string* err, std::string* warn, int width,
                     int height, const unsigned char* bytes, int size, void* user) {
  auto* context = static_cast<LoadContext*>(user);
  int w = 0, h = 0;
  if (size > 0 && encodedImageSize(bytes, static_cast<std::size_t>(size), w, h)) {
    if (w > kMaxGltfImageSide || h > kMaxGltfImageSide ||
        static_cast<std::size_t>(w) * static_cast<std::size_t>(h) > kMaxGltfImagePixels) {
      context->pointer = "/images/" + std::to_string(index);
      context->why = "the image is " + std::to_string(w) + "x" + std::to_string(h) +
                     " pixels, more than the cap (" + std::to_string(kMaxGltfImageSide) + " a side, " +
                     std::to_string(kMaxGltfImagePixels) + " pixels)";
      if (err) *err += context->why + "\n";
      return false;
    }
  }
  // No options: four 8- or 16-bit channels.
  if (!tinygltf::LoadImageData(image, index, err, warn, width, height, bytes, size, nullptr)) {
    if (context->why.empty()) {
      context->pointer = "/images/" + std::to_string(index);
      context->why = "cannot decode the image (PNG or JPEG)";
    }
    return false;
  }
  return true;
}

/// A non-negative integer of the JSON, or -1 when it is not one.
double declared(const nlohmann::json& object, const char* key) {
  if (!object.is_object()) return -1.0;
  const auto it = object.find(key);
  if (it == object.end() || !it->is_number()) return -1.0;
  return it->get<double>();
}

/// A declared size for a message: a whole number below 2^53 (where a
/// double holds every integer) as an integer, anything else in %g form
/// (9e+60): casting 9e60 to an integer type would be undefined.
std::string declaredText(double value) {
  if (value >= 0.0 && value < 9007199254740992.0 && value == std::floor(value))
    return std::to_string(static_cast<long long>(value));
  return formatShort(value);
}

/// The checks made on the JSON before tinygltf reads anything it names:
/// every buffer and image URI confined to the folder, every declared size
/// under its cap. A document that does not parse is left to tinygltf's error.
void checkDeclarations(const std::string& json_text, const std::string& file,
                       const std::filesystem::path& folder) {
  const nlohmann::json doc = nlohmann::json::parse(json_text, nullptr, false);
  if (!doc.is_object()) return;
  auto each = [&doc](const char* key, auto&& check) {
    const auto it = doc.find(key);
    if (it == doc.end() || !it->is_array()) return;
    for (std::size_t i = 0; i < it->size(); ++i)
      check((*it)[i], "/" + std::string(key) + "/" + std::to_string(i));
  };
  auto checkUri = [&](const nlohmann::json& item, const std::string& pointer) {
    if (!item.is_object()) return;
    const auto uri = item.find("uri");
    if (uri == item.end() || !uri->is_string()) return;
    const std::string text = uri->get<std::string>();
    if (folder.empty() && text.rfind("data:", 0) != 0)
      refuse(file, pointer + "/uri",
             "\"" + text + "\": a model read from memory may name no file, only data: URIs");
    if (const std::string why = uriOutsideFolder(text, folder); !why.empty())
      refuse(file, pointer + "/uri", "\"" + text + "\": " + why);
  };
  double total = 0.0;
  each("buffers", [&](const nlohmann::json& buffer, const std::string& pointer) {
    const double bytes = declared(buffer, "byteLength");
    total += std::max(bytes, 0.0);
    if (bytes > static_cast<double>(kMaxGltfBufferBytes) || total > static_cast<double>(kMaxGltfBufferBytes))
      refuse(file, pointer + "/byteLength",
             "declares " + declaredText(bytes) + " bytes; the buffers together may hold at most " +
                 std::to_string(kMaxGltfBufferBytes));
    checkUri(buffer, pointer);
  });
  each("bufferViews", [&](const nlohmann::json& view, const std::string& pointer) {
    if (declared(view, "byteLength") > static_cast<double>(kMaxGltfBufferBytes))
      refuse(file, pointer + "/byteLength",
             "declares more than the cap of " + std::to_string(kMaxGltfBufferBytes) + " bytes");
  });
  each("accessors", [&](const nlohmann::json& accessor, const std::string& pointer) {
    if (declared(accessor, "count") > static_cast<double>(kMaxGltfAccessorCount))
      refuse(file, pointer + "/count",
             "declares more than the cap of " + std::to_string(kMaxGltfAccessorCount) + " elements");
  });
  each("images", [&](const nlohmann::json& image, const std::string& pointer) {
    checkUri(image, pointer);
    for (const char* side : {"width", "height"})
      if (declared(image, side) > kMaxGltfImageSide)
        refuse(file, pointer + "/" + side,
               "declares more than the cap of " + std::to_string(kMaxGltfImageSide) + " pixels");
  });
}

class Reader {
 public:
  Reader(const tinygltf::Model& model, const std::string& file, const GltfModelCaps& caps)
      : model_(model), file_(file), caps_(caps) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& why) const {
    throw InputError(file_, pointer, why);
  }

  /// Element `i` of a float or integer accessor, `components` wide;
  /// normalised integers are scaled to [0, 1].
  template <typename Out>
  std::vector<Out> read(int accessor_index, int want_type, const std::string& pointer) const {
    if (accessor_index < 0 || static_cast<std::size_t>(accessor_index) >= model_.accessors.size())
      fail(pointer, "accessor index out of range");
    const tinygltf::Accessor& a = model_.accessors[static_cast<std::size_t>(accessor_index)];
    if (want_type >= 0 && a.type != want_type) fail(pointer, "unexpected accessor type");
    if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= model_.bufferViews.size())
      fail(pointer, "accessor without a buffer view (sparse accessors are not supported)");
    if (a.count > kMaxGltfAccessorCount)
      fail(pointer, "accessor of more than " + std::to_string(kMaxGltfAccessorCount) + " elements");
    const tinygltf::BufferView& view = model_.bufferViews[static_cast<std::size_t>(a.bufferView)];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model_.buffers.size())
      fail(pointer, "buffer index out of range");
    const std::vector<unsigned char>& data = model_.buffers[static_cast<std::size_t>(view.buffer)].data;
    const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
    const int component_size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
    if (components <= 0 || component_size <= 0) fail(pointer, "unsupported accessor component type");
    const std::size_t element = static_cast<std::size_t>(components * component_size);
    const std::size_t stride = view.byteStride ? view.byteStride : element;
    if (stride > 252 || stride < element) fail(pointer, "byteStride out of range");
    // The bounds without wrapping around: a count, offset or stride as large
    // as a size_t can hold is an error here, not an allocation below.
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
      fail(pointer, "its buffer view reads past its buffer");
    if (a.byteOffset > view.byteLength) fail(pointer, "accessor starts past its buffer view");
    const std::size_t begin = view.byteOffset + a.byteOffset;
    const std::size_t room = view.byteLength - a.byteOffset;  // bytes from begin to the view's end
    if (a.count > 0 && (element > room || (a.count - 1) > (room - element) / stride))
      fail(pointer, "accessor reads past its buffer view");
    // Indices are unsigned integers (glTF 2.0, 3.7.2.1): a float would be cast
    // to an index, NaN and 1e30 included.
    if (std::is_integral<Out>::value && a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
      fail(pointer,
           "indices must be unsigned bytes, shorts or ints (componentType 5121, 5123, 5125), not floats");
    const double scale = !a.normalized                                               ? 1.0
                         : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE  ? 1.0 / 255.0
                         : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 1.0 / 65535.0
                                                                                     : 1.0;
    std::vector<Out> out;
    out.reserve(a.count * static_cast<std::size_t>(components));
    for (std::size_t i = 0; i < a.count; ++i) {
      const unsigned char* p = data.data() + begin + i * stride;
      for (int c = 0; c < components; ++c) {
        const unsigned char* q = p + c * component_size;
        switch (a.componentType) {
          case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, q, 4);
            out.push_back(static_cast<Out>(f));
            break;
          }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
            std::uint32_t v;
            std::memcpy(&v, q, 4);
            out.push_back(static_cast<Out>(v));
            break;
          }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, q, 2);
            out.push_back(static_cast<Out>(v * scale));
            break;
          }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            out.push_back(static_cast<Out>(*q * scale));
            break;
          default:
            fail(pointer, "unsupported accessor component type " + std::to_string(a.componentType));
        }
      }
    }
    return out;
  }

  /// The decoded image behind texture `index` as 8-bit sRGB RGBA, shared by
  /// every part that uses it.
  std::shared_ptr<const Texture> texture(int index, const std::string& pointer) const {
    if (index < 0 || static_cast<std::size_t>(index) >= model_.textures.size())
      fail(pointer + "/index", "texture index out of range");
    const tinygltf::Texture& t = model_.textures[static_cast<std::size_t>(index)];
    const std::string texture_pointer = "/textures/" + std::to_string(index);
    if (t.source < 0 || static_cast<std::size_t>(t.source) >= model_.images.size())
      fail(texture_pointer + "/source", "image index out of range (or an extension's image, not supported)");
    if (const auto it = textures_.find(index); it != textures_.end()) return it->second;
    const tinygltf::Image& image = model_.images[static_cast<std::size_t>(t.source)];
    const std::string image_pointer = "/images/" + std::to_string(t.source);
    const std::size_t channels = static_cast<std::size_t>(image.component);
    const std::size_t bytes_per = image.bits == 16 ? 2 : 1;
    const std::size_t pixels = static_cast<std::size_t>(std::max(image.width, 0)) *
                               static_cast<std::size_t>(std::max(image.height, 0));
    if (pixels == 0 || channels < 1 || channels > 4 || (image.bits != 8 && image.bits != 16) ||
        image.image.size() != pixels * channels * bytes_per)
      fail(image_pointer, image.uri.empty() ? "the image was not decoded"
                                            : "the image \"" + image.uri + "\" could not be read or decoded");
    auto out = std::make_shared<Texture>();
    out->width = image.width;
    out->height = image.height;
    out->rgba.resize(4 * pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
      std::uint8_t c[4] = {0, 0, 0, 255};
      for (std::size_t k = 0; k < channels; ++k)  // 16-bit: the high byte (little-endian in memory)
        c[k] = image.image[(i * channels + k) * bytes_per + (bytes_per - 1)];
      if (channels <= 2) {  // grey (+ alpha)
        c[3] = channels == 2 ? c[1] : 255;
        c[1] = c[2] = c[0];
      }
      std::memcpy(&out->rgba[4 * i], c, 4);
    }
    if (t.sampler >= 0 && static_cast<std::size_t>(t.sampler) < model_.samplers.size()) {
      const tinygltf::Sampler& sampler = model_.samplers[static_cast<std::size_t>(t.sampler)];
      for (const auto& [mode, target] :
           {std::pair{sampler.wrapS, &out->wrap_s}, {sampler.wrapT, &out->wrap_t}})
        if (mode == 10497 || mode == 33071 || mode == 33648) *target = mode;
    }
    textures_[index] = out;
    return out;
  }

  void addMesh(int mesh_index, const glm::dmat4& transform, Model& out) {
    const std::string mesh_pointer = "/meshes/" + std::to_string(mesh_index);
    if (mesh_index < 0 || static_cast<std::size_t>(mesh_index) >= model_.meshes.size())
      fail(mesh_pointer, "mesh index out of range");
    const tinygltf::Mesh& mesh = model_.meshes[static_cast<std::size_t>(mesh_index)];
    const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(transform)));
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& primitive = mesh.primitives[p];
      const std::string pointer = mesh_pointer + "/primitives/" + std::to_string(p);
      if (primitive.mode != -1 && primitive.mode != TINYGLTF_MODE_TRIANGLES)
        fail(pointer + "/mode", "only triangles (mode 4) are supported");
      const auto position = primitive.attributes.find("POSITION");
      if (position == primitive.attributes.end()) fail(pointer + "/attributes", "no POSITION");
      count(parts_, 1, caps_.parts, "parts (primitives)", pointer);
      MeshPart part;
      part.name = mesh.name;
      const std::vector<float> xyz =
          read<float>(position->second, TINYGLTF_TYPE_VEC3, pointer + "/attributes/POSITION");
      count(vertices_, xyz.size() / 3, caps_.vertices, "vertices", pointer + "/attributes/POSITION");
      for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
        part.positions.emplace_back(transform * glm::dvec4(xyz[i], xyz[i + 1], xyz[i + 2], 1.0));
      if (primitive.indices >= 0) {
        part.indices = read<std::uint32_t>(primitive.indices, TINYGLTF_TYPE_SCALAR, pointer + "/indices");
      } else {
        for (std::uint32_t i = 0; i < part.positions.size(); ++i) part.indices.push_back(i);
      }
      if (part.indices.size() % 3 != 0) fail(pointer + "/indices", "not a whole number of triangles");
      count(triangles_, part.indices.size() / 3, caps_.triangles, "triangles", pointer + "/indices");
      for (std::uint32_t i : part.indices)
        if (i >= part.positions.size()) fail(pointer + "/indices", "index out of range");
      if (primitive.material >= 0 && static_cast<std::size_t>(primitive.material) < model_.materials.size()) {
        const std::string material_pointer = "/materials/" + std::to_string(primitive.material);
        const tinygltf::Material& material = model_.materials[static_cast<std::size_t>(primitive.material)];
        part.double_sided = material.doubleSided;
        const tinygltf::PbrMetallicRoughness& pbr = material.pbrMetallicRoughness;
        const std::vector<double>& c = pbr.baseColorFactor;
        if (c.size() == 4)
          part.base_color = glm::vec4(static_cast<float>(c[0]), static_cast<float>(c[1]),
                                      static_cast<float>(c[2]), static_cast<float>(c[3]));
        if (pbr.baseColorTexture.index >= 0) {
          const std::string texture_pointer = material_pointer + "/pbrMetallicRoughness/baseColorTexture";
          if (pbr.baseColorTexture.texCoord != 0)
            fail(texture_pointer + "/texCoord", "only TEXCOORD_0 is supported");
          const auto uv = primitive.attributes.find("TEXCOORD_0");
          if (uv == primitive.attributes.end())
            fail(pointer + "/attributes",
                 "the material has a baseColorTexture but the primitive no TEXCOORD_0");
          const std::vector<float> st =
              read<float>(uv->second, TINYGLTF_TYPE_VEC2, pointer + "/attributes/TEXCOORD_0");
          if (st.size() / 2 != part.positions.size())
            fail(pointer + "/attributes/TEXCOORD_0", "count differs from POSITION");
          for (std::size_t i = 0; i + 1 < st.size(); i += 2) part.uvs.emplace_back(st[i], st[i + 1]);
          part.base_color_texture = texture(pbr.baseColorTexture.index, texture_pointer);
        }
      }
      const auto normal = primitive.attributes.find("NORMAL");
      if (normal != primitive.attributes.end()) {
        const std::vector<float> n =
            read<float>(normal->second, TINYGLTF_TYPE_VEC3, pointer + "/attributes/NORMAL");
        if (n.size() != xyz.size()) fail(pointer + "/attributes/NORMAL", "count differs from POSITION");
        for (std::size_t i = 0; i + 2 < n.size(); i += 3)
          part.normals.emplace_back(glm::normalize(normal_matrix * glm::dvec3(n[i], n[i + 1], n[i + 2])));
      } else {
        // Flat normals: one vertex per triangle corner. Only the geometry is
        // rebuilt; the material's fields stay on `part`.
        count(vertices_, part.indices.size() - std::min(part.indices.size(), part.positions.size()),
              caps_.vertices, "vertices", pointer + "/attributes");
        MeshPart flat;
        for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
          const glm::vec3 a = part.positions[part.indices[t]], b = part.positions[part.indices[t + 1]],
                          c = part.positions[part.indices[t + 2]];
          const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
          for (std::size_t k = 0; k < 3; ++k) {
            flat.indices.push_back(static_cast<std::uint32_t>(flat.positions.size()));
            flat.positions.push_back(part.positions[part.indices[t + k]]);
            flat.normals.push_back(n);
            if (!part.uvs.empty()) flat.uvs.push_back(part.uvs[part.indices[t + k]]);
          }
        }
        part.positions = std::move(flat.positions);
        part.normals = std::move(flat.normals);
        part.indices = std::move(flat.indices);
        part.uvs = std::move(flat.uvs);
      }
      if (glm::determinant(glm::dmat3(transform)) < 0.0)  // mirrored: keep front faces counter-clockwise
        for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3)
          std::swap(part.indices[t + 1], part.indices[t + 2]);
      out.parts.push_back(std::move(part));
    }
  }

  void addNode(int node_index, const glm::dmat4& parent, Model& out, int depth) {
    if (node_index < 0 || static_cast<std::size_t>(node_index) >= model_.nodes.size())
      fail("/nodes", "node index " + std::to_string(node_index) + " out of range");
    if (depth > 64) fail("/nodes", "node tree deeper than 64 (a cycle?)");
    // glTF nodes form disjoint trees: a node listed twice (two parents, or a
    // child listed twice) would be drawn once per path, which doubles per
    // level: 40 levels of it are a trillion meshes from a few hundred bytes.
    if (visited_.size() != model_.nodes.size()) visited_.assign(model_.nodes.size(), false);
    if (visited_[static_cast<std::size_t>(node_index)])
      fail("/nodes/" + std::to_string(node_index), "is reached twice in the scene (a node has one parent)");
    visited_[static_cast<std::size_t>(node_index)] = true;
    const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(node_index)];
    const glm::dmat4 transform = parent * nodeMatrix(node);
    if (node.mesh >= 0) addMesh(node.mesh, transform, out);
    for (int child : node.children) addNode(child, transform, out, depth + 1);
  }

 private:
  /// Adds `n` to `total`, failing at `pointer` past `cap` (kMaxGltfModel*).
  void count(std::size_t& total, std::size_t n, std::size_t cap, const char* what,
             const std::string& pointer) const {
    total += n;
    if (total > cap)
      fail(pointer, std::string("the model's parts would hold more than the cap of ") + std::to_string(cap) +
                        " " + what + " together (each mesh counted once per node that places it)");
  }

  const tinygltf::Model& model_;
  const std::string& file_;
  mutable std::map<int, std::shared_ptr<const Texture>> textures_;
  std::vector<bool> visited_;  ///< nodes already placed
  GltfModelCaps caps_;
  std::size_t parts_ = 0, vertices_ = 0, triangles_ = 0;  ///< of the parts placed so far
};

}  // namespace

namespace {

/// The default scene's meshes of a parsed glTF (or every mesh where there is no scene).
Model modelFromGltf(const tinygltf::Model& gltf, const std::string& name, const GltfModelCaps& caps) {
  Reader reader(gltf, name, caps);
  Model model;
  if (!gltf.scenes.empty()) {
    const std::size_t scene = gltf.defaultScene >= 0 ? static_cast<std::size_t>(gltf.defaultScene) : 0;
    if (scene >= gltf.scenes.size()) reader.fail("/scene", "default scene out of range");
    for (int node : gltf.scenes[scene].nodes) reader.addNode(node, glm::dmat4(1.0), model, 0);
  } else {
    for (std::size_t m = 0; m < gltf.meshes.size(); ++m)
      reader.addMesh(static_cast<int>(m), glm::dmat4(1.0), model);
  }
  if (model.parts.empty()) throw InputError(name, "", "glTF has no triangle meshes");
  return model;
}

}  // namespace

namespace {

/// A .glb's bytes or a .gltf's text, confined by `context` (an empty folder:
/// read from memory, so no buffer or image may name a file).
Model loadConfined(const std::vector<unsigned char>& bytes, const std::string& name, LoadContext& context) {
  // A binary glTF: "glTF", version, length, then the JSON chunk (length, "JSON").
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  std::string json_text;
  if (!binary) {
    json_text.assign(bytes.begin(), bytes.end());
  } else if (bytes.size() >= 20) {
    std::uint32_t chunk = 0;
    std::memcpy(&chunk, bytes.data() + 12, 4);
    if (chunk <= bytes.size() - 20) json_text.assign(bytes.begin() + 20, bytes.begin() + 20 + chunk);
  }
  checkDeclarations(json_text, name, context.folder);

  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &context});
  loader.SetImageLoader(&loadImageCapped, &context);
  tinygltf::Model gltf;
  std::string error, warning;
  const std::string base_dir = context.folder.string();
  const auto size = static_cast<unsigned int>(std::min<std::size_t>(bytes.size(), 0xFFFFFFFFu));
  const bool ok = binary ? loader.LoadBinaryFromMemory(&gltf, &error, &warning, bytes.data(), size, base_dir)
                         : loader.LoadASCIIFromString(&gltf, &error, &warning, json_text.data(),
                                                      static_cast<unsigned int>(json_text.size()), base_dir);
  if (!context.why.empty()) throw InputError(name, context.pointer, context.why);
  if (!ok) throw InputError(name, "", "cannot read glTF: " + (error.empty() ? warning : error));
  return modelFromGltf(gltf, name, context.caps);
}

}  // namespace

Model loadModel(const std::string& path) {
  std::vector<unsigned char> bytes;
  if (std::string why; !readCapped(path, bytes, why)) throw InputError(path, "", why);
  LoadContext context;
  context.folder = std::filesystem::path(path).parent_path();
  if (context.folder.empty()) context.folder = ".";
  return loadConfined(bytes, path, context);
}

Model loadModelFromBytes(const std::string& bytes, const std::string& name, const GltfModelCaps& caps) {
  if (bytes.size() > kMaxGltfFileBytes)
    throw InputError(name, "", "holds more than the cap of " + std::to_string(kMaxGltfFileBytes) + " bytes");
  LoadContext context;  // no folder: every file URI is refused
  context.caps = caps;
  return loadConfined(std::vector<unsigned char>(bytes.begin(), bytes.end()), name, context);
}

void saveModel(const std::string& path, const Model& model) {
  GlbWriter writer("liondance_assets");
  std::vector<int> nodes;
  for (const MeshPart& part : model.parts) {
    if (part.base_color_texture)  // would be lost without a word
      throw std::invalid_argument("saveModel: part \"" + part.name +
                                  "\" has a base-colour texture; the writer stores base colour factors only");
    std::vector<float> positions, normals;
    for (const glm::vec3& p : part.positions) positions.insert(positions.end(), {p.x, p.y, p.z});
    for (const glm::vec3& n : part.normals) normals.insert(normals.end(), {n.x, n.y, n.z});
    const int p = writer.addFloats(positions, 3, part.positions.size(), GlbTarget::kVertices, true);
    const int n = writer.addFloats(normals, 3, part.normals.size(), GlbTarget::kVertices, false);
    const int i = writer.addIndices(part.indices);
    GlbMaterial material;
    material.name = part.name;
    material.base_color = {part.base_color.r, part.base_color.g, part.base_color.b, part.base_color.a};
    material.double_sided = part.double_sided;
    GlbNode node;
    node.name = part.name;
    node.mesh = writer.addMesh(part.name, p, n, i, writer.addMaterial(material));
    nodes.push_back(writer.addNode(node));
  }
  writer.addScene("", nodes);
  writer.save(path);
}

}  // namespace liondance
