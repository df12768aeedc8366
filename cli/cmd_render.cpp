// liondance render SCENE [--motion motion.json | --still] -o OUT [--format png|exr|both]
//   [--size WxH] [--samples N] [--backend auto|osmesa|egl] [--device N]
//   [--png-compression 0..9] [--threads N] [--frames A[:B]] [--timings]

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <regex>
#include <string>

#include "commands.h"
#include "liondance/animator/animator.h"
#include "liondance/animator/motion_io.h"
#include "liondance/base/input_error.h"
#include "liondance/offscreen/render_job.h"
#include "liondance/planner/scene.h"
#include "liondance/planner/search.h"
#include "scene_input.h"

namespace liondance::cli {
namespace {

void parseSize(const std::string& text, RenderOptions& options) {
  std::smatch m;
  if (!std::regex_match(text, m, std::regex(R"((\d{1,5})x(\d{1,5}))")))
    throw InputError::option("--size",
                             "must be WIDTHxHEIGHT in pixels (e.g. 1280x720), not \"" + text + "\"");
  options.render.width = std::stoi(m[1]);
  options.render.height = std::stoi(m[2]);
}

void parseFrames(const std::string& text, RenderOptions& options) {
  std::smatch m;
  if (!std::regex_match(text, m, std::regex(R"((\d{1,9})(:(\d{1,9}))?)")))
    throw InputError::option("--frames",
                             "must be FIRST or FIRST:LAST (frame indices from 0), not \"" + text + "\"");
  options.first_frame = std::stoi(m[1]);
  options.last_frame = m[3].matched ? std::stoi(m[3]) : options.first_frame;
}

}  // namespace

CommandRun addRenderCommand(CLI::App& app) {
  struct Options {
    SceneInput input;
    std::string motion, output, format = "png", size, backend = "auto", frames, exr_compression = "zip";
    std::optional<int> samples;
    int device = -1;
    int png_compression = 1;
    int threads = 0;
    bool still = false;
    bool timings = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub =
      app.add_subcommand("render", "Render the dance offscreen to PNG/EXR frames (OSMesa or EGL)");
  addSceneInput(*sub, o->input, true, "Scene file (JSON); default: the built-in default scene");
  auto* motion_option = sub->add_option(
      "--motion", o->motion, "Motion file (liondance-motion/1); default: plan and animate the scene");
  sub->add_flag("--still", o->still, "Render one frame of the poles only (no planning, no dancers)")
      ->excludes(motion_option);
  sub->add_option("-o,--output", o->output,
                  "Output directory (frame_0000.png, ...) or pattern such as out/lion_####.png")
      ->required();
  sub->add_option("--format", o->format, "png, exr or both (default png)");
  sub->add_option("--size", o->size,
                  "WIDTHxHEIGHT in pixels (default: the scene's render section, else 1280x720)");
  sub->add_option("--samples", o->samples, "MSAA samples 1, 2, 4, 8, 16 (default: the scene's, else 4)");
  sub->add_option("--backend", o->backend, "auto (EGL device, EGL surfaceless, OSMesa), osmesa or egl");
  sub->add_option("--device", o->device,
                  "EGL device index (default: $LIONDANCE_EGL_DEVICE, else the first GPU)");
  sub->add_option("--png-compression", o->png_compression, "PNG zlib level 0..9 (default 1, fast)");
  sub->add_option("--exr-compression", o->exr_compression,
                  "EXR: zip (default, fast level), none, rle or piz");
  sub->add_option("--threads", o->threads, "Encoder threads (default: one per hardware thread)");
  sub->add_option("--frames", o->frames, "Render frames FIRST[:LAST] only (indices from 0)");
  sub->add_flag("--timings", o->timings, "Print the draw / resolve / read-back / encode split");
  sub->footer(
      "Exit codes: 0 rendered, 1 the scene has no plan, 2 bad input, 3 no back end could start or a write "
      "failed.\n"
      "See offscreen/README.md for the scene file's \"render\" section.");
  return [o]() {
    RenderOptions options;
    options.context.backend = parseBackend(o->backend, "--backend");
    if (o->device < -1) throw InputError::option("--device", "must be a device index >= 0");
    if (o->device >= 0 && options.context.backend == Backend::kOsmesa)
      throw InputError::option("--device", "selects an EGL device; --backend osmesa has none");
    options.context.device = o->device;
    options.formats = parseFormats(o->format, "--format");
    options.output = o->output;
    options.png_compression = o->png_compression;
    options.exr_compression = parseExrCompression(o->exr_compression, "--exr-compression");
    options.render.samples = o->samples;
    options.encode_threads = o->threads;
    if (!o->size.empty()) parseSize(o->size, options);
    if (!o->frames.empty()) parseFrames(o->frames, options);
    options.validate();

    const Scene scene = loadSceneInput(o->input);
    std::optional<Motion> motion;
    if (!o->motion.empty()) {
      motion = loadMotion(o->motion);
      if (motion->scene != scene.name)
        std::fprintf(stderr, "liondance: warning: %s was made for scene \"%s\", not \"%s\"\n",
                     o->motion.c_str(), motion->scene.c_str(), scene.name.c_str());
    } else if (!o->still) {
      const Plan plan = planScene(scene);
      if (plan.status != SearchStatus::kFound) {
        std::fprintf(stderr, "liondance: %s: no plan to animate (%s); --still renders the poles alone\n",
                     sceneLabel(o->input).c_str(), toString(plan.status));
        return kExitNegative;
      }
      motion = animate(scene, plan, parseAnimationSettings(scene));
    }
    const RenderReport report = renderSequence(scene, motion ? &*motion : nullptr, options, &std::cout);
    std::printf("rendered %d frame(s) %dx%d, %d samples, %zu triangles: %zu file(s) in %.2f s (%.1f fps)\n",
                report.frames, report.width, report.height, report.samples, report.triangles,
                report.files.size(), report.wall, report.fps());
    if (o->timings) {
      const double n = report.frames > 0 ? report.frames : 1;
      std::printf(
          "per frame: draw %.1f ms, resolve %.1f ms, read-back %.1f ms, encode %.1f ms (on workers)\n",
          1e3 * report.draw / n, 1e3 * report.resolve / n, 1e3 * report.read_back / n,
          1e3 * report.encode / n);
      std::printf("wall %.3f s, cpu %.3f s\n", report.wall, report.cpu);
    }
    return kExitOk;
  };
}

}  // namespace liondance::cli
