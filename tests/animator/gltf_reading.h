#pragma once
// Reading back what the glTF export wrote (tinygltf's model): the glTF tests'
// lookups of a node by name and of an animation channel's keyframe values.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace liondance::test {

/// The index of the first node named `name`, or -1.
inline int nodeNamed(const tinygltf::Model& model, const std::string& name) {
  for (std::size_t i = 0; i < model.nodes.size(); ++i)
    if (model.nodes[i].name == name) return static_cast<int>(i);
  return -1;
}

/// The values the first animation's sampler holds for node `n` and
/// `path_name` ("translation", "rotation", "scale", "weights"), as floats;
/// empty when no channel targets them.
inline std::vector<float> channelValues(const tinygltf::Model& model, int n, const std::string& path_name) {
  for (const auto& c : model.animations.at(0).channels) {
    if (c.target_node != n || c.target_path != path_name) continue;
    const tinygltf::Accessor& a = model.accessors.at(static_cast<std::size_t>(
        model.animations[0].samplers.at(static_cast<std::size_t>(c.sampler)).output));
    const tinygltf::BufferView& v = model.bufferViews.at(static_cast<std::size_t>(a.bufferView));
    const auto* p = reinterpret_cast<const float*>(
        model.buffers.at(static_cast<std::size_t>(v.buffer)).data.data() + v.byteOffset + a.byteOffset);
    return std::vector<float>(p, p + a.count * static_cast<std::size_t>(tinygltf::GetNumComponentsInType(
                                                   static_cast<std::uint32_t>(a.type))));
  }
  return {};
}

}  // namespace liondance::test
