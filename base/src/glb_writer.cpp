#include "liondance/base/glb_writer.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "liondance/base/atomic_file.h"

namespace liondance {

struct GlbWriter::Impl {
  tinygltf::Model model;
  std::vector<GlbNode> nodes;

  int addView(const void* data, std::size_t bytes, GlbTarget target) {
    auto& buffer = model.buffers.front().data;
    while (buffer.size() % 4) buffer.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    view.target = static_cast<int>(target);
    const auto* p = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), p, p + bytes);
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size() - 1);
  }

  template <typename Index>
  int addIndices(const std::vector<Index>& values, int component_type) {
    tinygltf::Accessor a;
    a.bufferView = addView(values.data(), values.size() * sizeof(Index), GlbTarget::kIndices);
    a.componentType = component_type;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = values.size();
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size() - 1);
  }
};

GlbWriter::GlbWriter(const std::string& generator) : impl_(std::make_unique<Impl>()) {
  impl_->model.asset.version = "2.0";
  impl_->model.asset.generator = generator;
  impl_->model.buffers.emplace_back();
}

GlbWriter::~GlbWriter() = default;

int GlbWriter::addFloats(const std::vector<float>& values, int components, std::size_t count,
                         GlbTarget target, bool bounds) {
  const int types[] = {0, TINYGLTF_TYPE_SCALAR, TINYGLTF_TYPE_VEC2, TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4};
  if (components < 1 || components > 4 || values.size() != count * static_cast<std::size_t>(components))
    throw std::logic_error("GlbWriter::addFloats: values do not match count x components");
  tinygltf::Accessor a;
  a.bufferView = impl_->addView(values.data(), values.size() * sizeof(float), target);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = types[components];
  a.count = count;
  if (bounds) {
    const std::size_t n = static_cast<std::size_t>(components);
    a.minValues.assign(n, 1e300);
    a.maxValues.assign(n, -1e300);
    for (std::size_t i = 0; i < values.size(); ++i) {
      a.minValues[i % n] = std::min(a.minValues[i % n], static_cast<double>(values[i]));
      a.maxValues[i % n] = std::max(a.maxValues[i % n], static_cast<double>(values[i]));
    }
  }
  impl_->model.accessors.push_back(a);
  return static_cast<int>(impl_->model.accessors.size() - 1);
}

int GlbWriter::addIndices(const std::vector<std::uint16_t>& values) {
  return impl_->addIndices(values, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
}

int GlbWriter::addIndices(const std::vector<std::uint32_t>& values) {
  return impl_->addIndices(values, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
}

int GlbWriter::addJoints(const std::vector<std::uint16_t>& values) {
  if (values.size() % 4) throw std::logic_error("GlbWriter::addJoints: not four joints per vertex");
  tinygltf::Accessor a;
  a.bufferView = impl_->addView(values.data(), values.size() * sizeof(std::uint16_t), GlbTarget::kVertices);
  a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  a.type = TINYGLTF_TYPE_VEC4;
  a.count = values.size() / 4;
  impl_->model.accessors.push_back(a);
  return static_cast<int>(impl_->model.accessors.size() - 1);
}

int GlbWriter::addMatrices(const std::vector<float>& values) {
  if (values.size() % 16) throw std::logic_error("GlbWriter::addMatrices: not 16 floats per matrix");
  tinygltf::Accessor a;
  a.bufferView = impl_->addView(values.data(), values.size() * sizeof(float), GlbTarget::kNone);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = TINYGLTF_TYPE_MAT4;
  a.count = values.size() / 16;
  impl_->model.accessors.push_back(a);
  return static_cast<int>(impl_->model.accessors.size() - 1);
}

int GlbWriter::addMaterial(const GlbMaterial& material) {
  tinygltf::Material m;
  m.name = material.name;
  m.pbrMetallicRoughness.baseColorFactor.assign(material.base_color.begin(), material.base_color.end());
  m.pbrMetallicRoughness.metallicFactor = material.metallic;
  m.pbrMetallicRoughness.roughnessFactor = material.roughness;
  m.pbrMetallicRoughness.baseColorTexture.index = material.base_color_texture;
  m.doubleSided = material.double_sided;
  impl_->model.materials.push_back(m);
  return static_cast<int>(impl_->model.materials.size() - 1);
}

int GlbWriter::addTexture(const std::string& png, int wrap_s, int wrap_t) {
  tinygltf::Image image;
  image.mimeType = "image/png";
  image.bufferView = impl_->addView(png.data(), png.size(), GlbTarget::kNone);
  impl_->model.images.push_back(image);
  tinygltf::Sampler sampler;
  sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
  sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
  sampler.wrapS = wrap_s;
  sampler.wrapT = wrap_t;
  impl_->model.samplers.push_back(sampler);
  tinygltf::Texture texture;
  texture.source = static_cast<int>(impl_->model.images.size() - 1);
  texture.sampler = static_cast<int>(impl_->model.samplers.size() - 1);
  impl_->model.textures.push_back(texture);
  return static_cast<int>(impl_->model.textures.size() - 1);
}

int GlbWriter::addMesh(const std::string& name, int positions, int normals, int indices, int material,
                       int uvs) {
  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] = positions;
  primitive.attributes["NORMAL"] = normals;
  if (uvs >= 0) primitive.attributes["TEXCOORD_0"] = uvs;
  primitive.indices = indices;
  primitive.material = material;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(primitive);
  impl_->model.meshes.push_back(mesh);
  return static_cast<int>(impl_->model.meshes.size() - 1);
}

int GlbWriter::addSkinnedMesh(const std::string& name, int positions, int normals, int indices, int material,
                              int joints, int weights) {
  const int mesh = addMesh(name, positions, normals, indices, material);
  tinygltf::Primitive& primitive = impl_->model.meshes.back().primitives.back();
  primitive.attributes["JOINTS_0"] = joints;
  primitive.attributes["WEIGHTS_0"] = weights;
  return mesh;
}

int GlbWriter::addSkin(const std::string& name, const std::vector<int>& joints, int inverse_bind_matrices) {
  tinygltf::Skin skin;
  skin.name = name;
  skin.joints = joints;
  skin.inverseBindMatrices = inverse_bind_matrices;
  impl_->model.skins.push_back(skin);
  return static_cast<int>(impl_->model.skins.size() - 1);
}

int GlbWriter::addNode(const GlbNode& node) {
  impl_->nodes.push_back(node);
  return static_cast<int>(impl_->nodes.size() - 1);
}

GlbNode& GlbWriter::node(int index) { return impl_->nodes.at(static_cast<std::size_t>(index)); }

int GlbWriter::addAnimation(const std::string& name) {
  tinygltf::Animation animation;
  animation.name = name;
  impl_->model.animations.push_back(animation);
  return static_cast<int>(impl_->model.animations.size() - 1);
}

void GlbWriter::addChannel(int animation, int node, const std::string& path, int input, int output) {
  tinygltf::Animation& a = impl_->model.animations.at(static_cast<std::size_t>(animation));
  tinygltf::AnimationSampler sampler;
  sampler.input = input;
  sampler.output = output;
  sampler.interpolation = "LINEAR";
  a.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = static_cast<int>(a.samplers.size() - 1);
  channel.target_node = node;
  channel.target_path = path;
  a.channels.push_back(channel);
}

void GlbWriter::addScene(const std::string& name, const std::vector<int>& nodes) {
  tinygltf::Scene scene;
  scene.name = name;
  scene.nodes = nodes;
  impl_->model.scenes.push_back(scene);
  impl_->model.defaultScene = 0;
}

std::string GlbWriter::encode() const {
  tinygltf::Model model = impl_->model;
  for (const GlbNode& n : impl_->nodes) {
    tinygltf::Node node;
    node.name = n.name;
    node.mesh = n.mesh;
    node.translation = n.translation;
    node.rotation = n.rotation;
    node.scale = n.scale;
    node.children = n.children;
    node.skin = n.skin;
    model.nodes.push_back(std::move(node));
  }
  auto& buffer = model.buffers.front().data;
  buffer.resize((buffer.size() + 3) / 4 * 4, 0);
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true))
    throw std::runtime_error("tinygltf could not encode the glTF binary");
  return out.str();
}

void GlbWriter::save(const std::string& path) const {
  std::string bytes;
  try {
    bytes = encode();
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  }
  writeFileAtomically(path, bytes);
}

}  // namespace liondance
