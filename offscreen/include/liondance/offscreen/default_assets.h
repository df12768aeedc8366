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

#include "liondance/offscreen/model.h"

namespace liondance {

// The moving parts of lion_head.glb, found by the start of their part names
// (MeshPart::name). The renderer draws them apart from the rest of the head,
// in the head's frame (x right, y forward, z up, metres):
// - the lower jaw ("lion_head.jaw", "lion_head.jaw.tongue", ...) turns about
//   the hinge line through kLionJawHinge along +x by -jaw × kLionJawOpenDeg
//   (its front goes down; jaw 0 is shut, as modelled);
// - each eyelid ("lion_head.eyelid_left", "lion_head.eyelid_right") turns
//   about the line through its eye's centre along +x by -eyelids ×
//   kLionEyelidShutDeg (the lid comes forward and down over the eye; 0 is
//   open, as modelled).
inline constexpr char kLionJawPart[] = "lion_head.jaw";
inline constexpr char kLionEyelidLeftPart[] = "lion_head.eyelid_left";
inline constexpr char kLionEyelidRightPart[] = "lion_head.eyelid_right";
inline const glm::vec3 kLionJawHinge{0.0f, -0.03f, -0.15f};
inline const glm::vec3 kLionEyeLeft{-0.125f, 0.205f, 0.09f};
inline const glm::vec3 kLionEyeRight{0.125f, 0.205f, 0.09f};
constexpr float kLionJawOpenDeg = 35.0f;
constexpr float kLionEyelidShutDeg = 135.0f;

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
/// -y), and the plate as a polygon on top. `banded`: the gold bands and a
/// 10-sided plate (14 triangles); else the red post and a hexagonal plate
/// (6 triangles).
Model makePoleImpostor(bool banded);

/// A floor tile without seams, the boards' colour: the far floor's level of
/// detail (where a seam would be under half a pixel wide).
Model makeGroundCoarse();

/// Every default asset, in a fixed order.
const std::vector<DefaultAsset>& defaultAssets();

/// Where the renderer finds default assets: $LIONDANCE_ASSETS_DIR when set,
/// else share/liondance/assets in the nearest of the executable's folder and
/// its three parents (<prefix>/share/... for an installed
/// <prefix>/bin/liondance; the build tree stages <build>/share/...), else the
/// installed location (where the error will then point). Never a source path.
std::string defaultAssetsDir();

}  // namespace liondance
