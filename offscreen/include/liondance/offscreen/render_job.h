#pragma once
// A whole sequence: create the context, draw every frame of a motion (or a
// still of the poles without one), encode on worker threads, report timings.

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "liondance/animator/motion.h"
#include "liondance/offscreen/context.h"
#include "liondance/offscreen/frame_image.h"
#include "liondance/offscreen/output_paths.h"
#include "liondance/offscreen/render_settings.h"
#include "liondance/planner/scene.h"

namespace liondance {

struct RenderOptions {
  ContextRequest context;
  std::vector<ImageFormat> formats{ImageFormat::kPng};
  std::string output = "out";  ///< directory or pattern (output_paths.h)
  ExrCompression exr_compression = ExrCompression::kZip;
  int png_compression = 1;  ///< zlib level 0..9; 1 is fast
  RenderOverrides render;   ///< override the scene's render section (checked like it)
  int encode_threads = 0;   ///< encoder threads; 0: one per hardware thread
  int first_frame = 0;      ///< first frame index to render
  int last_frame = -1;      ///< last frame index to render; -1: the motion's last

  /// Checks the options that are not render-section overrides (those are
  /// checked by applyRenderOverrides); InputError naming the option.
  void validate() const;
};

/// Sums over the sequence, seconds.
struct RenderReport {
  std::string backend;   ///< GlContext::name()
  std::string renderer;  ///< GL_RENDERER
  int width = 0, height = 0, samples = 0;
  int frames = 0;
  std::size_t triangles = 0;  ///< drawn in the last frame
  std::vector<std::string> files;
  double draw = 0.0, resolve = 0.0, read_back = 0.0;
  double encode = 0.0;  ///< summed over worker threads
  double wall = 0.0;    ///< whole sequence, context creation excluded
  double cpu = 0.0;     ///< process CPU time (user + system) over the same span
  double fps() const { return wall > 0.0 ? frames / wall : 0.0; }
};

/// Renders `motion`'s frames (a single still at t = 0 when `motion` is null).
/// `log` receives the chosen back end and renderer, and failed attempts.
/// Throws InputError for bad options or assets, std::runtime_error when no
/// back end starts or a file cannot be written.
RenderReport renderSequence(const Scene& scene, const Motion* motion, const RenderOptions& options,
                            std::ostream* log);

}  // namespace liondance
