#pragma once
// The default meshes (scenes/assets/*.glb), built in code so that the asset
// tool writes them reproducibly and tests can regenerate and compare them.
// Each is in its own unit frame; the renderer scales and places it:
//   ground.glb     square [-1, 1]^2 at z = 0, facing +z
//   pole.glb       cylinder of radius 1 from z = 0 to z = 1; "plate" is its top cap
//   bone.glb       cylinder of radius 1 from z = 0 to z = 1 (a limb between two joints)
//   lion_head.glb  the lion's head around its origin, facing +y (x right, z up:
//                  the animator's body frame), about 0.6 m
//   lion_body.glb  cylinder of radius 1 from z = 0 to z = 1 (a cloth segment)

#include <string>
#include <vector>

#include "liondance/offscreen/model.h"

namespace liondance {

struct DefaultAsset {
  std::string file;  ///< file name under the assets directory
  Model (*make)();
};

/// pole.glb with `segments` around (the shipped file has 32): the far poles'
/// level of detail.
Model makePoleMesh(int segments);

/// Every default asset, in a fixed order.
const std::vector<DefaultAsset>& defaultAssets();

/// Where the renderer finds default assets: $LIONDANCE_ASSETS_DIR when set,
/// else share/liondance/assets in the nearest of the executable's folder and
/// its three parents (<prefix>/share/... for an installed
/// <prefix>/bin/liondance; the build tree stages <build>/share/...), else the
/// installed location (where the error will then point). Never a source path.
std::string defaultAssetsDir();

}  // namespace liondance
