#pragma once
// A whole sequence: create the context, draw every frame of a motion (or a
// still of the poles without one), encode on worker threads, report timings.

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "liondance/animator/motion.h"
#include "liondance/farm/frame_spec.h"
#include "liondance/farm/progress.h"
#include "liondance/offscreen/render_choices.h"
#include "liondance/offscreen/render_settings.h"
#include "liondance/planner/scene.h"

namespace liondance {

/// How far a sequence has got (farm/progress.h).
using RenderProgress = Progress;

struct RenderOptions {
  ContextRequest context;
  std::vector<ImageFormat> formats{ImageFormat::kPng};
  std::string output = "out";  ///< directory or pattern (output_paths.h)
  ExrCompression exr_compression = ExrCompression::kZip;
  int png_compression = 1;  ///< deflate level 0..9; 1 is fast
  RenderOverrides render;   ///< override the scene's render section (checked like it)
  /// Folders besides the scene's own that may hold the assets its render
  /// section names (render --assets-root DIR, repeatable; confineSceneAssets).
  std::vector<std::string> assets_roots;
  int encode_threads = 0;  ///< encoder threads; 0: one per hardware thread
  /// The frames to render, in the grammar of farm/frame_spec.h ("0-239x2",
  /// "0,5,9", "10:20"); "" for every frame of the motion.
  std::string frames;
  Shard shard;                 ///< this run's share of the selected frames
  bool skip_existing = false;  ///< keep frames whose files exist and decode; clear dead runs' temporaries
  /// Called after each frame is drawn (and once before the first), from the drawing thread.
  std::function<void(const RenderProgress&)> progress;
  /// Polled before each frame and by the encoders before each frame's files:
  /// nonzero (a signal number, base/stop_signal.h) stops the run. Frames being
  /// written are finished, frames drawn but not begun are dropped; the report
  /// says how far it got. Empty: never stop.
  std::function<int()> stop;

  /// Checks the options that are not render-section overrides (those are
  /// checked by applyRenderOverrides); InputError naming the setting (the
  /// member's name: "formats", "png_compression", "encode_threads", "shard",
  /// "assets_roots"), which the command line maps to its flag.
  void validate() const;
};

/// Sums over the sequence, seconds.
struct RenderReport {
  std::string backend;   ///< GlContext::name()
  std::string renderer;  ///< GL_RENDERER
  int width = 0, height = 0, samples = 0;
  int frames = 0;                              ///< drawn and written by this run
  int skipped = 0;                             ///< already complete (--skip-existing)
  std::vector<std::string> stale_temporaries;  ///< dead runs' temporaries removed (--skip-existing)
  std::size_t triangles = 0;                   ///< drawn in the last frame
  std::vector<std::string> files;              ///< written by this run, in frame order
  int selected = 0;                            ///< frames this run was to draw or skip
  int stopped_by = 0;                          ///< the signal that stopped the run, 0 if none
  double draw = 0.0, resolve = 0.0, read_back = 0.0;
  double encode = 0.0;  ///< summed over worker threads
  double wall = 0.0;    ///< whole sequence, context creation excluded
  double cpu = 0.0;     ///< process CPU time (user + system) over the same span
  double fps() const { return wall > 0.0 ? frames / wall : 0.0; }
};

/// The file written beside the frames (in the output's directory),
/// "render.json": the scene, program, overrides, fps, frame count and size,
/// the same for every shard of one render, so clips and tools can read the
/// sequence's frame rate.
constexpr const char* kRenderInfoFile = "render.json";

/// The one check of a render's options and settings, before any long work:
/// validates `options`, parses the scene's render section (once), applies
/// `options.render` and confines the scene's assets to its folder and
/// `options.assets_roots`. InputError naming the setting or the scene field.
RenderSettings resolveRenderSettings(const Scene& scene, const RenderOptions& options);

/// Renders `motion`'s frames (a single still at t = 0 when `motion` is null)
/// with `settings`, which resolveRenderSettings(scene, options) gave.
/// `log` receives the chosen back end and renderer, and failed attempts.
/// Throws InputError for a bad output or frame selection, or bad assets,
/// std::runtime_error when no back end starts or a file cannot be written.
RenderReport renderSequence(const Scene& scene, const RenderSettings& settings, const Motion* motion,
                            const RenderOptions& options, std::ostream* log);
/// The same, resolving the settings first (tests, benchmarks).
RenderReport renderSequence(const Scene& scene, const Motion* motion, const RenderOptions& options,
                            std::ostream* log);

}  // namespace liondance
