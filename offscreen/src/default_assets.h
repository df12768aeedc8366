#pragma once
// The default meshes (scenes/assets/*.glb), built in code so that the asset
// tool writes them reproducibly and tests can regenerate and compare them.
// Each is in its own unit frame; the renderer scales and places it:
//   ground.glb     one floor tile, square [-1, 1]^2 at z = 0, facing +z: boards
//                  ("ground") and the seams between them ("ground.seams")
//   pole.glb       a pole of unit height under a plate of radius 1: the post
//                  (kPostRadius, red with gold bands at the foot and the top), the plate's rim and its
//                  top cap "plate" at z = 1, the last part
//   bone.glb       cylinder of radius 1 from z = 0 to z = 1 (a limb between two joints)
//   lion_head.glb  the lion's head around its origin, facing +y (x right, z up:
//                  the animator's body frame), about 0.6 m wide; its parts are
//                  named "lion_head.*" and three of them move (see below)
//   lion_body.glb  cylinder of radius 1 from z = 0 to z = 1 (a cloth segment)

#include <string>
#include <vector>

#include "liondance/animator/gltf_export.h"
#include "liondance/animator/lion_parts.h"
#include "liondance/offscreen/model.h"

namespace liondance {

// The moving parts of lion_head.glb (kLionJawPart, kLionEyelidLeftPart,
// kLionEyelidRightPart), their hinges (kLionJawHinge, kLionEyeLeft,
// kLionEyeRight) and angles are the animator's contract, shared with the glTF
// export: liondance/animator/lion_parts.h.

struct DefaultAsset {
  std::string file;  ///< file name under the assets directory
  Model (*make)();
};

/// The stage's proportions, in the meshes' unit frames.
constexpr float kPostRadius = 0.4f;        ///< post radius / plate radius
constexpr float kPlateThickness = 0.015f;  ///< plate rim / pole height
constexpr int kPoleSegments = 16;          ///< around the shipped pole
constexpr int kFloorBoardRows = 10;        ///< boards across a 2 m tile (0.2 m each)
constexpr float kFloorSeamWidth = 0.012f;  ///< tile units (m at the shipped 2 m tile)

/// pole.glb with `segments` around (the shipped file has kPoleSegments).
Model makePoleMesh(int segments);

/// The far poles' levels of detail, for a renderer that turns them to face
/// the camera: the post as quads across its axis (in the x-z plane, facing
/// -y), and the plate as a regular polygon of `corners` corners on top, one
/// at +x, with the unit disc's area (circumradius plateImpostorRadius).
/// `banded`: the gold bands (6 triangles for the post); else the red post
/// alone (2). The plate is corners - 2 triangles. std::invalid_argument
/// below 3 corners.
Model makePoleImpostor(bool banded, int corners);

/// The circumradius of a regular polygon of `corners` corners with the unit
/// disc's area: an impostor's plate covers what the disc covers, so a pole
/// neither brightens nor fades where its level of detail changes. Its
/// outline lies within radius - 1 outside the circle (at the corners) and
/// 1 - radius x cos(pi / corners) inside it: 0.25 and 0.11 for 4 corners,
/// 0.10 and 0.05 for 6, 0.05 and 0.03 for 8 (times the plate's radius).
float plateImpostorRadius(int corners);

/// A floor tile without seams, the boards' colour: the far floor's level of
/// detail (where a seam would be under half a pixel wide).
Model makeGroundCoarse();

/// The green's meshes and sizes (採青: gltf_export.h's GreenLook), built in
/// code and not shipped as files: the rod and its node rings (bamboo), the
/// cord (red), the bunch (green.heart, green.leaves, green.envelope,
/// green.envelope.gold) and a leaf of the spray (green.leaf, double-sided).
GreenLook makeGreenLook();

/// Every default asset, in a fixed order.
const std::vector<DefaultAsset>& defaultAssets();

/// Where the renderer finds default assets: $LIONDANCE_ASSETS_DIR when set,
/// else share/liondance/assets in the nearest of the executable's folder and
/// its three parents (<prefix>/share/... for an installed
/// <prefix>/bin/liondance; the build tree stages <build>/share/...), else the
/// installed location (where the error will then point). Never a source path.
std::string defaultAssetsDir();

}  // namespace liondance
