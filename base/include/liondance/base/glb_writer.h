#pragma once
// The one glTF 2.0 binary (.glb) writer of the program, shared by the
// animator's export and the asset tool. A thin layer over tinygltf (which no
// caller includes): one buffer, views 4-byte aligned in the order accessors
// are added, nodes/meshes/materials/animations in the order they are added.
// The bytes depend only on what was added.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace liondance {

/// What a buffer view holds (glTF bufferView.target).
enum class GlbTarget { kNone = 0, kVertices = 34962, kIndices = 34963 };

struct GlbMaterial {
  std::string name;
  std::array<double, 4> base_color{1.0, 1.0, 1.0, 1.0};  ///< linear RGBA (baseColorFactor)
  double metallic = 0.0;
  double roughness = 0.8;
  int base_color_texture = -1;  ///< a texture (addTexture) multiplied with base_color; -1: none
  bool double_sided = false;    ///< doubleSided (false: back faces culled)
};

struct GlbNode {
  std::string name;
  int mesh = -1;                    ///< -1: no mesh
  std::vector<double> translation;  ///< empty, or x, y, z
  std::vector<double> rotation;     ///< empty, or x, y, z, w
  std::vector<double> scale;        ///< empty, or x, y, z
  std::vector<int> children;
  int skin = -1;  ///< -1: no skin (a skinned node must be a root: glTF ignores its parents)
};

class GlbWriter {
 public:
  /// `generator` goes into asset.generator.
  explicit GlbWriter(const std::string& generator);
  ~GlbWriter();
  GlbWriter(const GlbWriter&) = delete;
  GlbWriter& operator=(const GlbWriter&) = delete;

  /// A float accessor of `count` elements of `components` (1: SCALAR, 2: VEC2,
  /// 3: VEC3, 4: VEC4) over a new view; with `bounds`, its min and max per component.
  int addFloats(const std::vector<float>& values, int components, std::size_t count, GlbTarget target,
                bool bounds);
  /// An index accessor (SCALAR, unsigned short or unsigned int).
  int addIndices(const std::vector<std::uint16_t>& values);
  int addIndices(const std::vector<std::uint32_t>& values);
  /// A skin's JOINTS_0: four unsigned-short joint indices per vertex.
  int addJoints(const std::vector<std::uint16_t>& values);
  /// A MAT4 float accessor (column-major, 16 floats each): inverse bind matrices.
  int addMatrices(const std::vector<float>& values);
  int addMaterial(const GlbMaterial& material);
  /// A texture of a PNG image (its bytes, in the buffer) with a sampler of
  /// glTF wrap modes `wrap_s`, `wrap_t` (10497 repeat, 33071 clamp to edge,
  /// 33648 mirrored repeat), linear filtering.
  int addTexture(const std::string& png, int wrap_s, int wrap_t);
  /// A mesh of one triangle primitive; `uvs`: a VEC2 accessor (TEXCOORD_0), or -1.
  int addMesh(const std::string& name, int positions, int normals, int indices, int material, int uvs = -1);
  /// A mesh of one skinned triangle primitive (JOINTS_0, WEIGHTS_0 accessors).
  int addSkinnedMesh(const std::string& name, int positions, int normals, int indices, int material,
                     int joints, int weights);
  /// A skin over `joints` (node indices) with their inverse bind matrices.
  int addSkin(const std::string& name, const std::vector<int>& joints, int inverse_bind_matrices);
  int addNode(const GlbNode& node);
  GlbNode& node(int index);
  /// A LINEAR sampler from accessor `input` (times) to `output` and a channel
  /// animating `path` ("translation", "rotation", "scale") of `node`, in animation
  /// `animation` (created by addAnimation).
  int addAnimation(const std::string& name);
  void addChannel(int animation, int node, const std::string& path, int input, int output);
  /// The default scene (the first one added).
  void addScene(const std::string& name, const std::vector<int>& nodes);

  /// The .glb bytes; std::runtime_error when tinygltf cannot encode.
  std::string encode() const;
  /// encode(), written to `path` through a temporary file (atomic_file.h).
  void save(const std::string& path) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace liondance
