// The thin wrapper over tinygltf (model.h).

// The TINYGLTF_* configuration comes from liondance_gltf (base/), with the
// program's one tinygltf implementation.
#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "liondance/base/glb_writer.h"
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

class Reader {
 public:
  Reader(const tinygltf::Model& model, const std::string& file) : model_(model), file_(file) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& why) const {
    throw InputError(file_, pointer, why);
  }

  /// Element `i` of a float or integer accessor, `components` wide.
  template <typename Out>
  std::vector<Out> read(int accessor_index, int want_type, const std::string& pointer) const {
    if (accessor_index < 0 || static_cast<std::size_t>(accessor_index) >= model_.accessors.size())
      fail(pointer, "accessor index out of range");
    const tinygltf::Accessor& a = model_.accessors[static_cast<std::size_t>(accessor_index)];
    if (want_type >= 0 && a.type != want_type) fail(pointer, "unexpected accessor type");
    if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= model_.bufferViews.size())
      fail(pointer, "accessor without a buffer view (sparse accessors are not supported)");
    const tinygltf::BufferView& view = model_.bufferViews[static_cast<std::size_t>(a.bufferView)];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model_.buffers.size())
      fail(pointer, "buffer index out of range");
    const std::vector<unsigned char>& data = model_.buffers[static_cast<std::size_t>(view.buffer)].data;
    const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
    const int component_size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(a.componentType));
    if (components <= 0 || component_size <= 0) fail(pointer, "unsupported accessor component type");
    const std::size_t element = static_cast<std::size_t>(components * component_size);
    const std::size_t stride = view.byteStride ? view.byteStride : element;
    // The bounds without wrapping around: a count, offset or stride as large
    // as a size_t can hold is an error here, not an allocation below.
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
      fail(pointer, "its buffer view reads past its buffer");
    if (a.byteOffset > view.byteLength) fail(pointer, "accessor starts past its buffer view");
    const std::size_t begin = view.byteOffset + a.byteOffset;
    const std::size_t room = view.byteLength - a.byteOffset;  // bytes from begin to the view's end
    if (a.count > 0 && (element > room || (a.count - 1) > (room - element) / stride))
      fail(pointer, "accessor reads past its buffer");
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
            out.push_back(static_cast<Out>(v));
            break;
          }
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            out.push_back(static_cast<Out>(*q));
            break;
          default:
            fail(pointer, "unsupported accessor component type " + std::to_string(a.componentType));
        }
      }
    }
    return out;
  }

  void addMesh(int mesh_index, const glm::dmat4& transform, Model& out) const {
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
      MeshPart part;
      part.name = mesh.name;
      const std::vector<float> xyz =
          read<float>(position->second, TINYGLTF_TYPE_VEC3, pointer + "/attributes/POSITION");
      for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
        part.positions.emplace_back(transform * glm::dvec4(xyz[i], xyz[i + 1], xyz[i + 2], 1.0));
      if (primitive.indices >= 0) {
        part.indices = read<std::uint32_t>(primitive.indices, TINYGLTF_TYPE_SCALAR, pointer + "/indices");
      } else {
        for (std::uint32_t i = 0; i < part.positions.size(); ++i) part.indices.push_back(i);
      }
      if (part.indices.size() % 3 != 0) fail(pointer + "/indices", "not a whole number of triangles");
      for (std::uint32_t i : part.indices)
        if (i >= part.positions.size()) fail(pointer + "/indices", "index out of range");
      const auto normal = primitive.attributes.find("NORMAL");
      if (normal != primitive.attributes.end()) {
        const std::vector<float> n =
            read<float>(normal->second, TINYGLTF_TYPE_VEC3, pointer + "/attributes/NORMAL");
        if (n.size() != xyz.size()) fail(pointer + "/attributes/NORMAL", "count differs from POSITION");
        for (std::size_t i = 0; i + 2 < n.size(); i += 3)
          part.normals.emplace_back(glm::normalize(normal_matrix * glm::dvec3(n[i], n[i + 1], n[i + 2])));
      } else {
        // Flat normals: one vertex per triangle corner.
        MeshPart flat;
        flat.name = part.name;
        for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
          const glm::vec3 a = part.positions[part.indices[t]], b = part.positions[part.indices[t + 1]],
                          c = part.positions[part.indices[t + 2]];
          const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
          for (const glm::vec3& v : {a, b, c}) {
            flat.indices.push_back(static_cast<std::uint32_t>(flat.positions.size()));
            flat.positions.push_back(v);
            flat.normals.push_back(n);
          }
        }
        part = std::move(flat);
      }
      if (glm::determinant(glm::dmat3(transform)) < 0.0)  // mirrored: keep front faces counter-clockwise
        for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3)
          std::swap(part.indices[t + 1], part.indices[t + 2]);
      if (primitive.material >= 0 && static_cast<std::size_t>(primitive.material) < model_.materials.size()) {
        const std::vector<double>& c = model_.materials[static_cast<std::size_t>(primitive.material)]
                                           .pbrMetallicRoughness.baseColorFactor;
        if (c.size() == 4)
          part.base_color = glm::vec4(static_cast<float>(c[0]), static_cast<float>(c[1]),
                                      static_cast<float>(c[2]), static_cast<float>(c[3]));
      }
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
  const tinygltf::Model& model_;
  const std::string& file_;
  std::vector<bool> visited_;  ///< nodes already placed
};

}  // namespace

namespace {

/// The default scene's meshes of a parsed glTF (or every mesh where there is no scene).
Model modelFromGltf(const tinygltf::Model& gltf, const std::string& name) {
  Reader reader(gltf, name);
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

Model loadModel(const std::string& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model gltf;
  std::string error, warning;
  const bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  const bool ok = binary ? loader.LoadBinaryFromFile(&gltf, &error, &warning, path)
                         : loader.LoadASCIIFromFile(&gltf, &error, &warning, path);
  if (!ok) throw InputError(path, "", "cannot read glTF: " + (error.empty() ? warning : error));
  return modelFromGltf(gltf, path);
}

Model loadModelFromBytes(const std::string& bytes, const std::string& name) {
  tinygltf::TinyGLTF loader;
  // Bytes have no folder: a buffer or image that names a file is refused
  // (tinygltf reports it as a load error) instead of being read from the
  // working directory.
  tinygltf::FsCallbacks no_files{};
  no_files.FileExists = [](const std::string&, void*) { return false; };
  no_files.ExpandFilePath = [](const std::string& path, void*) { return path; };
  no_files.ReadWholeFile = [](std::vector<unsigned char>*, std::string* err, const std::string& path, void*) {
    if (err) *err += "a model read from memory cannot refer to the file \"" + path + "\"\n";
    return false;
  };
  no_files.WriteWholeFile = [](std::string* err, const std::string&, const std::vector<unsigned char>&,
                               void*) {
    if (err) *err += "no files are written\n";
    return false;
  };
  loader.SetFsCallbacks(no_files);
  tinygltf::Model gltf;
  std::string error, warning;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const auto size = static_cast<unsigned int>(std::min<std::size_t>(bytes.size(), 0xFFFFFFFFu));
  const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  const bool ok = binary ? loader.LoadBinaryFromMemory(&gltf, &error, &warning, data, size, "")
                         : loader.LoadASCIIFromString(&gltf, &error, &warning, bytes.data(), size, "");
  if (!ok) throw InputError(name, "", "cannot read glTF: " + (error.empty() ? warning : error));
  return modelFromGltf(gltf, name);
}

void saveModel(const std::string& path, const Model& model) {
  GlbWriter writer("liondance_assets");
  std::vector<int> nodes;
  for (const MeshPart& part : model.parts) {
    std::vector<float> positions, normals;
    for (const glm::vec3& p : part.positions) positions.insert(positions.end(), {p.x, p.y, p.z});
    for (const glm::vec3& n : part.normals) normals.insert(normals.end(), {n.x, n.y, n.z});
    const int p = writer.addFloats(positions, 3, part.positions.size(), GlbTarget::kVertices, true);
    const int n = writer.addFloats(normals, 3, part.normals.size(), GlbTarget::kVertices, false);
    const int i = writer.addIndices(part.indices);
    GlbMaterial material;
    material.name = part.name;
    material.base_color = {part.base_color.r, part.base_color.g, part.base_color.b, part.base_color.a};
    GlbNode node;
    node.name = part.name;
    node.mesh = writer.addMesh(part.name, p, n, i, writer.addMaterial(material));
    nodes.push_back(writer.addNode(node));
  }
  writer.addScene("", nodes);
  writer.save(path);
}

}  // namespace liondance
