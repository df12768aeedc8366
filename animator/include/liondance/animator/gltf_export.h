#pragma once
// glTF 2.0 binary (.glb) export of a motion, drawn as the renderer draws it:
// the lion's head (its moving parts on hinge nodes), the painted poles, the
// dancers' limbs and the lion's skinned cloth, trousers and shoes, with one
// animation whose channels reproduce the motion file.

#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "liondance/animator/motion.h"
#include "liondance/base/mesh.h"
#include "liondance/planner/scene.h"

namespace liondance {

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
/// - the skinned meshes of lion_skin.h on root nodes of their own.
/// Materials: each part's base colour factor (times the dancer's tint for the
/// bones) and its base-colour texture, embedded as PNG. The bytes depend only
/// on the arguments. Throws std::runtime_error when it cannot write.
void exportGlb(const std::string& path, const Scene& scene, const Motion& motion, const ExportLook& look);

}  // namespace liondance
