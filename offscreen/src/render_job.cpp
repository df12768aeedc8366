#include "liondance/offscreen/render_job.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <ostream>
#include <thread>
#include <vector>

#include "context.h"
#include "encode_queue.h"
#include "frame_image.h"
#include "frame_renderer.h"
#include "liondance/base/atomic_file.h"
#include "liondance/base/format_version.h"
#include "liondance/base/input_error.h"
#include "liondance/base/json.h"
#include "liondance/base/version.h"
#include "liondance/farm/resume.h"
#include "liondance/offscreen/scene_view.h"
#include "output_paths.h"

namespace liondance {

namespace {

double processCpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto s = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return s(usage.ru_utime) + s(usage.ru_stime);
}

double since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Every file of frame `f` exists and decodes to the render's size.
bool frameIsComplete(const OutputNaming& naming, const std::vector<ImageFormat>& formats, int f,
                     const RenderSettings& settings) {
  for (ImageFormat format : formats) {
    const std::string path = naming.path(f, format);
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) return false;
    try {
      const ImageData image = readImage(path);
      if (image.width != settings.width || image.height != settings.height) return false;
    } catch (const std::exception&) {
      return false;
    }
  }
  return true;
}

void writeRenderInfo(const Scene& scene, const Motion* motion, const RenderSettings& settings,
                     int frame_count, const std::string& directory) {
  nlohmann::json info = nlohmann::json::object();
  info["format"] = formatString("render", FormatVersion{1, 0});
  info["scene"] = scene.name;
  info["program"] = std::string("liondance ") + kVersion;
  info["overrides"] = scene.overrides;
  info["fps"] = motion ? motion->fps : 0.0;
  info["frame_count"] = frame_count;
  info["width"] = settings.width;
  info["height"] = settings.height;
  info["samples"] = settings.samples;
  const std::filesystem::path dir =
      directory.empty() ? std::filesystem::path(".") : std::filesystem::path(directory);
  writeFileAtomically((dir / kRenderInfoFile).string(), formatJson(info));
}

}  // namespace

void RenderOptions::validate() const {
  if (formats.empty()) throw InputError::setting("formats", "no format chosen");
  if (png_compression < 0 || png_compression > 9)
    throw InputError::setting("png_compression", "must be 0..9");
  if (encode_threads < 0 || encode_threads > 256)
    throw InputError::setting("encode_threads", "must be 0..256");
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count)
    throw InputError::setting("shard", "shard " + std::to_string(shard.index) + " of " +
                                           std::to_string(shard.count) + " does not exist");
  for (const std::string& root : assets_roots) {
    std::error_code error;
    if (!std::filesystem::is_directory(root, error))
      throw InputError::setting("assets_roots", "\"" + root + "\" is not a folder");
  }
}

RenderSettings resolveRenderSettings(const Scene& scene, const RenderOptions& options) {
  options.validate();
  RenderSettings settings = parseRenderSettings(scene);
  applyRenderOverrides(options.render, settings);
  confineSceneAssets(scene, settings, options.assets_roots);
  return settings;
}

RenderReport renderSequence(const Scene& scene, const Motion* motion, const RenderOptions& options,
                            std::ostream* log) {
  return renderSequence(scene, resolveRenderSettings(scene, options), motion, options, log);
}

RenderReport renderSequence(const Scene& scene, const RenderSettings& settings, const Motion* motion,
                            const RenderOptions& options, std::ostream* log) {
  const OutputNaming naming(options.output);

  const int available = motion ? static_cast<int>(motion->frames.size()) : 1;
  FrameRun run(selectFrames(options.frames, available, options.shard), options.skip_existing,
               options.progress);

  std::string attempts;
  std::unique_ptr<GlContext> context = createContext(options.context, &attempts);
  RenderReport report;
  report.backend = context->name();
  report.renderer = context->renderer();
  if (log)
    *log << attempts << "backend: " << report.backend << " (" << report.renderer << ", OpenGL "
         << context->version() << ")\n";

  if (!naming.directory().empty()) std::filesystem::create_directories(naming.directory());
  report.stale_temporaries = run.clearDeadRuns(naming.directory());
  const bool with_depth =
      std::find(options.formats.begin(), options.formats.end(), ImageFormat::kExr) != options.formats.end();
  {
    // PNG from the display output (tone mapped per sample), EXR from the
    // linear one; both: the frame is drawn twice (frame_renderer.h).
    ColorOutputs outputs;
    outputs.display =
        std::find(options.formats.begin(), options.formats.end(), ImageFormat::kPng) != options.formats.end();
    outputs.linear = with_depth;
    FrameRenderer renderer(*context, settings.width, settings.height, settings.samples, outputs);
    const SceneModels models = loadSceneModels(renderer, settings.assets, motion && motion->green_rod);
    // After the meshes load: a bad asset leaves no render.json behind either.
    writeRenderInfo(scene, motion, settings, available, naming.directory());
    // Every frame's camera from the whole motion, whichever frames this run draws.
    const std::vector<Camera> cameras = cameraTrack(settings, motion);
    report.width = settings.width;
    report.height = settings.height;
    report.samples = settings.samples;

    const int threads = options.encode_threads > 0
                            ? options.encode_threads
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    std::mutex encode_mutex;
    // The frames whose files are all written, as they complete: 4 bytes a
    // frame while the run lasts (the file names are made at the end), so
    // memory stays flat over any sequence length.
    std::vector<int> written;
    auto stopSignal = [&options] { return options.stop ? options.stop() : 0; };
    const double cpu_start = processCpuSeconds();
    const auto wall_start = std::chrono::steady_clock::now();
    report.selected = run.selected();
    run.begin();
    {
      EncodeQueue queue(threads, threads + 1, [&stopSignal] { return stopSignal() != 0; });
      const auto complete = [&](int f) { return frameIsComplete(naming, options.formats, f, settings); };
      for (int f : run.frames()) {
        if (stopSignal() != 0) break;
        if (run.keep(f, complete)) continue;
        const MotionFrame* frame = motion ? &motion->frames[static_cast<std::size_t>(f)] : nullptr;
        const GreenRod* rod = motion && motion->green_rod ? &*motion->green_rod : nullptr;
        const FrameScene view = buildFrame(scene, settings, models, frame,
                                           cameras[motion ? static_cast<std::size_t>(f) : 0], rod);
        FramePixels* pixels = queue.acquire();
        FrameTimings timings;
        renderer.render(view, with_depth, *pixels, &timings);
        report.triangles = timings.triangles;
        report.draw += timings.draw;
        report.resolve += timings.resolve;
        report.read_back += timings.read_back;
        std::vector<std::string> paths;
        for (ImageFormat format : options.formats) paths.push_back(naming.path(f, format));
        queue.submit(pixels, [&, f, paths, formats = options.formats](const FramePixels& p) {
          const auto start = std::chrono::steady_clock::now();
          for (std::size_t i = 0; i < formats.size(); ++i) {
            if (formats[i] == ImageFormat::kPng)
              writePng(p, paths[i], options.png_compression);
            else
              writeExr(p, paths[i], options.exr_compression);
          }
          const double spent = since(start);
          std::lock_guard<std::mutex> lock(encode_mutex);
          report.encode += spent;
          written.push_back(f);
        });
        run.drawn();
      }
      queue.finish();
    }
    report.skipped = run.skipped();
    std::sort(written.begin(), written.end());
    report.frames = static_cast<int>(written.size());
    for (int f : written)
      for (ImageFormat format : options.formats) report.files.push_back(naming.path(f, format));
    // A signal that came after the last frame was written stopped nothing.
    if (report.frames + report.skipped < report.selected) report.stopped_by = stopSignal();
    report.wall = since(wall_start);
    report.cpu = processCpuSeconds() - cpu_start;
  }
  return report;
}

}  // namespace liondance
