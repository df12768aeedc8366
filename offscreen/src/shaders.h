#pragma once
// The renderer's GLSL programs. Their stages are the files of
// offscreen/shaders, embedded by the build (cmake/embed_shaders.cmake writes
// them into a generated .cpp as string literals, resolving each
// `#include "x.glsl"`); here each program's sources are put together, with
// `#version` and the variant's defines in front, and linked. A test
// (shaders_gltest.cpp) links every program and variant listed by
// programSources, so a typo in a shader fails a test, not a render.

#include <string>
#include <vector>

#include "gl_objects.h"

namespace liondance {

/// The embedded stages, by file: color.vert.glsl is kColorVert, etc.
namespace shader_source {
extern const char* const kColorVert;
extern const char* const kColorFrag;
extern const char* const kDepthFrag;
extern const char* const kSkyVert;
extern const char* const kSkyFrag;
}  // namespace shader_source

/// The colour program's variants (color.vert.glsl), a bit each:
/// LIONDANCE_SHADOWED, LIONDANCE_TEXTURED.
enum ColorVariant : int { kShadowed = 1, kTextured = 2 };
constexpr int kColorVariants = 4;

/// One program's two stages, whole (version and defines included).
struct ProgramSource {
  std::string name;  ///< for messages: "color shadowed textured", "sky 4 samples"
  std::string vertex;
  std::string fragment;
};

/// The colour pass's program in `variant` (ColorVariant bits).
ProgramSource colorProgramSource(int variant);
/// Depth only: the colour vertex shader without variants, an empty fragment shader.
ProgramSource depthProgramSource();
/// The sky, and with `samples` > 1 the resolve of that many samples.
ProgramSource skyProgramSource(int samples);
/// Every program a renderer with `samples` links.
std::vector<ProgramSource> programSources(int samples);

/// Compiles and links; std::runtime_error with the program's name and the
/// driver's log when a stage does not compile or the program does not link.
GlProgram linkProgram(const ProgramSource& source);

}  // namespace liondance
