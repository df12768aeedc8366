# Writes OUTPUT: a C++ file defining liondance::cli::defaultSceneText() as the
# bytes of INPUT (scenes/default.json). Run by the build whenever INPUT changes.
file(READ ${INPUT} text)
string(FIND "${text}" ")liondance_scene\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter")
endif()
file(WRITE ${OUTPUT}.tmp "// Generated from scenes/default.json by cli/embed_default_scene.cmake; do not edit.
#include \"scene_input.h\"

namespace liondance::cli {

const std::string& defaultSceneText() {
  static const std::string text = R\"liondance_scene(${text})liondance_scene\";
  return text;
}

}  // namespace liondance::cli
")
file(RENAME ${OUTPUT}.tmp ${OUTPUT})
