#pragma once
// The one place that knows which flag gives which setting. Libraries name
// their settings in errors (InputError::setting: "render.size", "frames",
// "assets_roots"); the command line shows the flag the user typed
// ("--size", "--frames", "--assets-root").

#include <string>
#include <vector>

#include "liondance/base/input_error.h"

namespace liondance::cli {

struct SettingFlag {
  const char* setting;  ///< as the library names it
  const char* flag;     ///< as the command line spells it
};

/// Every setting a library may name, with its flag.
const std::vector<SettingFlag>& settingFlags();

/// `error` as the command line shows it: a setting given by no file is named
/// by its flag ("render.size: ..." -> "--size: ..."), and a setting named in
/// the reason ("... with assets_roots") too where its name cannot be an
/// English word (it holds '_' or '.'). Other errors come back unchanged.
InputError withFlags(const InputError& error);

}  // namespace liondance::cli
