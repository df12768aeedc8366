#pragma once
// The lion's skinned meshes, one geometry for the renderer, the glTF export
// and the tests: the cloth body (one open-bottomed tube skinned along the
// motion's `body` curve, from the back of the head over both dancers to a
// short tail, with a fringe along its lower edges) and the dancers' legs
// (trousers in the lion's fur colour over hip, knee and ankle, and shoes).
// Linear blend skinning with at most four joints a vertex, as glTF does it:
// a vertex's world position is sum_j w_j · world_j · inverse(bind_j) · v.
// Metres, motion (world) space, z up.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "liondance/animator/motion.h"

namespace liondance {

/// The shapes of the cloth, trousers and shoes (m, for a leg length R of
/// 0.95 m; `scaled` multiplies every length by R / 0.95).
struct LionSkinDimensions {
  double cloth_half_width = 0.39;   ///< m, half the cloth's width at the top arch's foot
  double cloth_arch_height = 0.22;  ///< m from the ridge (the body curve) down to the arch's foot
  double cloth_depth = 0.60;        ///< m from the ridge down to the lower edge, over the tail dancer
  double cloth_front_depth = 0.95;  ///< m from the ridge down to the lower edge, over the head dancer
  double deep_until = 0.12;         ///< fraction of the tube's length over which it is front_depth deep
  double shallow_from = 0.45;       ///< fraction from which it is cloth_depth deep
  double cloth_rise = 0.03;         ///< m the ridge of the cloth sits above the body curve
  double cloth_flare = 1.12;        ///< the lower edge's width over the arch's width
  double fringe_length = 0.10;      ///< m the fringe hangs below the lower edge
  double tail_taper_from = 0.86;    ///< fraction of the tube's length where the tail starts to narrow
  double tail_end_scale = 0.18;     ///< the tail tip's cross-section over the body's
  double head_end_scale = 0.85;     ///< the cross-section at the back of the head over the body's
  double trouser_hip_radius = 0.105;
  double trouser_knee_radius = 0.082;
  double trouser_cuff_radius = 0.085;  ///< at the ankle: baggy trousers flare
  double shoe_half_width = 0.06;
  double shoe_heel = 0.06;   ///< m the shoe reaches behind the ankle
  double shoe_toe = 0.06;    ///< m the shoe reaches past the toe joint
  double shoe_top = 0.05;    ///< m the shoe's top is above the ankle
  double shoe_sole = 0.066;  ///< m the sole is below the ankle (ankle_height is 0.07)

  LionSkinDimensions scaled(double k) const;
};

/// What a mesh is made of: its colour comes from the scene's body material
/// (cloth and trousers, the lion's fur colour) or the lion's palette.
enum class LionMaterial { kCloth, kFringe, kTrousers, kShoes };

/// Default linear RGBA of each material (the renderer takes the cloth and
/// the trousers from the scene's body material instead).
std::array<float, 4> lionMaterialColor(LionMaterial material);
const char* lionMaterialName(LionMaterial material);
/// Whether its meshes are seen from both sides (glTF doubleSided): the cloth
/// and the fringe are open sheets, and the trousers are tubes whose inside
/// shows at the cuff; the shoes are closed, so only their front faces draw.
bool lionMaterialDoubleSided(LionMaterial material);

/// One mesh in its bind pose, bound to joints of a LionSkin.
struct SkinnedMesh {
  std::string name;
  LionMaterial material = LionMaterial::kCloth;
  std::vector<glm::vec3> positions;  ///< bind pose
  std::vector<glm::vec3> normals;    ///< bind pose, unit
  std::vector<std::uint32_t> indices;
  std::vector<std::array<std::uint16_t, 4>>
      joints;                                 ///< distinct where weighted; unused slots are 0, weight 0
  std::vector<std::array<float, 4>> weights;  ///< sum to 1
};

/// The joints and meshes: always, in this order, the cloth, the fringe, then
/// for the head dancer and the tail dancer, left then right, the trousers and
/// the shoe (the cloth and fringe are empty when the body has under 2 points).
/// Joints, in order: `lion_body.<i>` for each body
/// control point (x the lion's right, y towards the head, z its up), then for
/// the head dancer and the tail dancer, left then right: `<dancer>.<side>_thigh`
/// (at the hip, -z along the thigh), `_shin` (at the knee, -z along the shin),
/// `_foot` (at the ankle, y the toe's horizontal direction, z up).
struct LionSkin {
  std::vector<std::string> joints;
  std::vector<glm::dmat4> bind;  ///< each joint's transform in the bind pose
  std::vector<SkinnedMesh> meshes;
};

/// The scale of the lion's bodies for a scene's leg length R: R / 0.95 m.
double lionScale(double leg_length);

/// The bind pose for motions like `reference` (its body point count and leg
/// lengths); `k` is R / 0.95.
LionSkin lionSkin(const MotionFrame& reference, double k,
                  const LionSkinDimensions& dimensions = LionSkinDimensions{});

/// The world transform of each joint of `skin` at `frame` (rotation and
/// translation only).
std::vector<glm::dmat4> lionJointTransforms(const LionSkin& skin, const MotionFrame& frame);

/// A mesh posed: positions and normals, world space.
struct PosedMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
};

/// Every mesh of `skin` posed by `joints` (lionJointTransforms).
std::vector<PosedMesh> poseLionSkin(const LionSkin& skin, const std::vector<glm::dmat4>& joints);

/// The leg bones the trousers and shoes replace (hip-knee, knee-ankle,
/// ankle-toe): a renderer draws no other limb there.
bool isCoveredLegBone(const Bone& bone);

}  // namespace liondance
