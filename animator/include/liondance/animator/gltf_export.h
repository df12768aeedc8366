#pragma once
// glTF 2.0 binary (.glb) export of a motion, drawn as the renderer draws it:
// the lion's head (its moving parts on hinge nodes), the painted poles, the
// dancers' limbs and the lion's skinned cloth, trousers and shoes, with one
// animation whose channels reproduce the motion file.

#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "liondance/animator/motion.h"
#include "liondance/base/mesh.h"
#include "liondance/planner/scene.h"

namespace liondance {

/// The green (採青) as drawn: its meshes, each in its unit frame, and the
/// sizes that place them. offscreen's greenLook() (scene_view.h) builds the
/// shipped one; the renderer and the export place it alike (greenStand,
/// greenCord, greenBunch, greenLeaf). Metres.
struct GreenLook {
  Model rod;                   ///< unit cylinder (radius 1, z from 0 to 1), bamboo: the rod, and its arm
  Model ring;                  ///< unit cylinder: one of the bamboo's nodes
  Model cord;                  ///< unit cylinder: the cord from the rod to the bunch
  Model bunch;                 ///< the bunch of leaves with its red envelope, around its centre, at scale 1
  Model leaf;                  ///< one spat-out leaf around its centre, lying in the x-y plane
  double rod_radius = 0.02;    ///< the rod from its base to its tip
  double arm_radius = 0.012;   ///< the arm from the tip to above the hang point
  double cord_radius = 0.004;  ///< the cord down to the bunch
  double ring_radius = 0.026;  ///< a node of the bamboo
  double ring_length = 0.02;   ///< along the rod
  double ring_spacing = 0.4;   ///< from the base, along the rod
  double bunch_top = 0.08;  ///< where the cord is tied: this far above the bunch's centre (its z), at scale 1
};

/// A node's transform as glTF writes it: translate · rotate · scale.
struct Trs {
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
  glm::dvec3 scale{1.0};
  glm::dmat4 matrix() const;
};

/// One still piece of the green's stand.
struct GreenStandPiece {
  enum Kind { kRod, kRing, kArm } kind;
  Trs trs;  ///< of GreenLook::rod (kRod, kArm) or GreenLook::ring
};
/// The stand: the rod from `rod.base` to `rod.tip`; a node ring every
/// `ring_spacing` from the base (none within `ring_spacing / 2` of the tip);
/// the arm from the tip across to above `rod.hang` when that is more than
/// 2 cm from the tip horizontally. Nothing for a rod of no length.
std::vector<GreenStandPiece> greenStand(const GreenRod& rod, const GreenLook& look);
/// Where the cord starts: the arm's end above the hang point, or the tip without an arm.
glm::dvec3 greenCordTop(const GreenRod& rod);
/// The cord (GreenLook::cord) from greenCordTop down to where the bunch is
/// tied (`bunch_top` above its centre, turned and scaled with it) while the
/// green is on the rod; scale 0 otherwise (no green, off the rod, no
/// length). `previous` keeps the rotation on one hemisphere from frame to frame.
Trs greenCord(const GreenRod& rod, const GreenPose* green, const GreenLook& look,
              const glm::dquat& previous = glm::dquat(1.0, 0.0, 0.0, 0.0));
/// The bunch (GreenLook::bunch): at the pose, scaled uniformly by `scale`.
Trs greenBunch(const GreenPose& green);
/// A leaf (GreenLook::leaf) at its pose.
Trs greenLeaf(const LeafPose& leaf);

/// What the export draws: the meshes the renderer would load for the scene
/// (its render.assets, else the shipped ones), in their unit frames.
struct ExportLook {
  Model head;           ///< the lion's head, in its frame; parts named by lion_parts.h move
  Model pole;           ///< one pole of unit height and plate radius 1, scaled to each pole
  Model bone;           ///< the unit cylinder (radius 1, z from 0 to 1) of each limb, tinted per dancer
  glm::vec4 fur{1.0f};  ///< linear RGBA of the cloth and the trousers (the body material's)
  /// One floor tile ([-1, 1]^2 at z = 0) and where the renderer lays it:
  /// each tile's centre (x, y) and half size; no tiles: no floor.
  Model ground;
  struct Tile {
    glm::dvec2 centre{0.0}, half{1.0};
  };
  std::vector<Tile> ground_tiles;
  /// The green, drawn when the motion has one (a rod, or a frame with the
  /// green or leaves); a look without its meshes gives the nodes alone.
  GreenLook green;
};

/// Writes `motion` with `look` (the scene's poles static) to `path` through a
/// temporary file. Nodes, z up under one root turned to glTF's y up:
/// - "pole.I": translation (x, y, 0), scale (radius, radius, height), a child
///   node per part of look.pole (one mesh per part, shared by every pole);
/// - "ground.K" per floor tile: translation (centre, 0), scale (half, 1), a
///   child node per part of look.ground (shared likewise);
/// - "head.J" / "tail.J" per joint (translation channel) and "head.A-B" per
///   bone not covered by the trousers: translation, rotation and scale
///   channels placing look.bone between the joints (radius dancerBoneRadius);
/// - "lion_head": translation and rotation channels; its still parts as
///   children; each moving group (jaw, left eyelid, right eyelid) under a
///   node "lion_head.jaw_hinge" / "lion_head.eyelid_left_hinge" /
///   "lion_head.eyelid_right_hinge" whose translation is the hinge's pivot and
///   whose rotation channel is lionHeadHinge's turn, over the parts' vertices
///   moved by -pivot: what lionHeadPartTransform gives;
/// - the skinned meshes of lion_skin.h on root nodes of their own;
/// - with a green (motion 1.3), under the root: "green_rod" (still: the rod
///   from base to tip), "green_rod.ring.K" and "green_rod.arm" (greenStand),
///   each with a child node per part of look.green.rod / .ring; "green_cord"
///   (translation, rotation, scale channels: greenCord, scale 0 off the rod);
///   "green" (translation, rotation, scale channels: greenBunch, scale 0 in
///   the frames without the green: before it hangs and once eaten) with a
///   child per part of look.green.bunch; "green.leaf.K" per leaf of the
///   spray (translation, rotation, scale channels: scale 0 until spat, the
///   leaf's first pose held before). Channels only for what the motion has;
///   a motion without a green writes the same bytes as before.
/// Materials: each part's base colour factor (times the dancer's tint for the
/// bones) and its base-colour texture, embedded as PNG. The bytes depend only
/// on the arguments. Throws std::runtime_error when it cannot write.
void exportGlb(const std::string& path, const Scene& scene, const Motion& motion, const ExportLook& look);

}  // namespace liondance
