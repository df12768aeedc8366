// liondance render [SCENE] [--set POINTER=VALUE]... [--motion motion.json | --still] -o OUT
//   [--format png|exr|both] [--size WxH] [--samples N] [--camera fixed|follow|orbit]
//   [--backend auto|osmesa|egl] [--device N] [--png-compression 0..9] [--threads N]
//   [--frames SPEC] [--shard I/N|auto] [--skip-existing] [--quiet] [--timings] [--assets-root DIR]...

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "dance.h"
#include "liondance/animator/animator.h"
#include "liondance/animator/motion_io.h"
#include "liondance/base/enum_names.h"
#include "liondance/base/image_size.h"
#include "liondance/base/input_error.h"
#include "liondance/base/stop_signal.h"
#include "liondance/farm/progress.h"
#include "liondance/offscreen/render_job.h"
#include "liondance/offscreen/render_settings.h"
#include "liondance/planner/scene.h"
#include "liondance/planner/search.h"
#include "scene_input.h"

namespace liondance::cli {

CommandRun addRenderCommand(CLI::App& app) {
  struct Options {
    SceneInput input;
    std::string motion, output, format = "png", size, backend = "auto", frames, exr_compression = "zip";
    std::optional<int> samples;
    std::string shard, camera;
    std::vector<std::string> assets_roots;
    bool skip_existing = false;
    bool quiet = false;
    double progress_every = 5.0;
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
  sub->add_option("--png-compression", o->png_compression,
                  "PNG deflate level 0..9 (default 1, fast; 9 smallest)");
  sub->add_option("--exr-compression", o->exr_compression,
                  "EXR: zip (default, fast level), none, rle or piz");
  sub->add_option("--threads", o->threads, "Encoder threads (default: one per hardware thread)");
  sub->add_option(
      "--frames", o->frames,
      "Frames to render, indices from 0: 0-239, 0-239x2 (every 2nd), 0,5,9, 0-10,20-30x5; A:B clamps B "
      "to the last frame");
  sub->add_option(
      "--shard", o->shard,
      "I/N: render shard I (from 0) of N, a deterministic share of the frames; auto: from a Slurm job "
      "array or a Kubernetes Indexed Job (JOB_COMPLETION_INDEX of LIONDANCE_SHARD_COUNT)");
  sub->add_flag("--skip-existing", o->skip_existing,
                "Keep frames whose files exist and decode; remove temporaries of runs that are gone");
  sub->add_option("--camera", o->camera,
                  "Camera: fixed, follow, orbit, side, front or top (default: the scene's render section)");
  sub->add_option("--assets-root", o->assets_roots,
                  "A folder, besides the scene's own, that may hold the meshes its render.assets names "
                  "(repeatable)")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_flag("-q,--quiet", o->quiet, "No progress on stderr (the summary line stays)");
  sub->add_option("--progress-every", o->progress_every,
                  "Seconds between progress lines when stderr is not a terminal (default 5)")
      ->check(CLI::Range(0.0, 86400.0));
  sub->add_flag("--timings", o->timings, "Print the draw / resolve / read-back / encode split");
  sub->footer(
      "Exit codes: 0 rendered, 1 the scene has no plan, 2 bad input, 3 no back end could start or a write "
      "failed, 143 / 130 stopped by SIGTERM / SIGINT (the frames written are whole; --skip-existing "
      "finishes).\n"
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
    if (!o->size.empty()) {
      const ImageSize size = parseImageSize(o->size, "", "--size");
      options.render.width = size.width;
      options.render.height = size.height;
    }
    options.frames = o->frames;
    if (!o->shard.empty()) {
      options.shard = parseShard(o->shard, [](const char* name) -> const char* { return std::getenv(name); });
      std::fprintf(stderr, "liondance: render: shard %d of %d (%s)\n", options.shard.index,
                   options.shard.count,
                   (options.shard.source.empty() ? "--shard " + o->shard : options.shard.source).c_str());
    }
    options.skip_existing = o->skip_existing;
    options.assets_roots = o->assets_roots;
    if (!o->camera.empty()) options.render.camera = parseName(kCameraModeNames, o->camera, "", "--camera");
    if (!o->quiet) options.progress = ProgressReport(isatty(STDERR_FILENO) != 0, o->progress_every);
    // SIGTERM / SIGINT: finish or drop the frames in hand and say how far it got.
    installStopHandlers();
    options.stop = stopSignal;

    const Scene scene = loadSceneInput(o->input);
    // The options and the render section, checked once, before the search.
    const RenderSettings settings = resolveRenderSettings(scene, options);
    std::optional<Motion> motion;
    if (!o->motion.empty()) {
      motion = loadMotion(o->motion);
      if (motion->scene != scene.name)
        std::fprintf(stderr, "liondance: warning: %s was made for scene \"%s\", not \"%s\"\n",
                     o->motion.c_str(), motion->scene.c_str(), scene.name.c_str());
    } else if (!o->still) {
      Dance dance = planAndAnimate(scene);
      if (!dance.motion) {
        std::fprintf(stderr, "liondance: %s: no plan to animate (%s); --still renders the poles alone\n",
                     sceneLabel(o->input).c_str(), toString(dance.plan.status));
        return kExitNegative;
      }
      motion = std::move(dance.motion);
    }
    const RenderReport report =
        renderSequence(scene, settings, motion ? &*motion : nullptr, options, &std::cout);
    for (const std::string& removed : report.stale_temporaries)
      std::fprintf(stderr, "liondance: render: removed %s, left by a run that is gone\n", removed.c_str());
    std::printf(
        "rendered %d frame(s) %dx%d, %d samples, %zu triangles: %zu file(s) in %.2f s (%.1f fps)%s\n",
        report.frames, report.width, report.height, report.samples, report.triangles, report.files.size(),
        report.wall, report.fps(),
        report.skipped ? ("; " + std::to_string(report.skipped) + " kept from an earlier run").c_str() : "");
    if (report.stopped_by != 0) {
      if (!o->quiet && isatty(STDERR_FILENO)) std::fputc('\n', stderr);  // end the bar's line
      std::fprintf(stderr,
                   "liondance: render: stopped by %s after %d of %d frames; rerun with --skip-existing to "
                   "finish\n",
                   stopSignalName(report.stopped_by), report.frames + report.skipped, report.selected);
      return 128 + report.stopped_by;
    }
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
