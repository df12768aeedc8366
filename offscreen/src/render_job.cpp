#include "liondance/offscreen/render_job.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <ostream>
#include <thread>

#include "liondance/base/input_error.h"
#include "liondance/offscreen/encode_queue.h"
#include "liondance/offscreen/frame_image.h"
#include "liondance/offscreen/frame_renderer.h"
#include "liondance/offscreen/scene_view.h"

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

}  // namespace

void RenderOptions::validate() const {
  if (formats.empty()) throw InputError("", "--format", "no format chosen");
  if (png_compression < 0 || png_compression > 9) throw InputError("", "--png-compression", "must be 0..9");
  if (encode_threads < 0 || encode_threads > 256) throw InputError("", "--threads", "must be 0..256");
  if (first_frame < 0) throw InputError("", "--frames", "first frame must be >= 0");
  if (last_frame >= 0 && last_frame < first_frame)
    throw InputError("", "--frames", "last frame is before the first");
}

RenderReport renderSequence(const Scene& scene, const Motion* motion, const RenderOptions& options,
                            std::ostream* log) {
  options.validate();
  RenderSettings settings = parseRenderSettings(scene);
  applyRenderOverrides(options.render, settings);
  const OutputNaming naming(options.output);

  const int available = motion ? static_cast<int>(motion->frames.size()) : 1;
  const int first = options.first_frame;
  const int last = options.last_frame < 0 ? available - 1 : std::min(options.last_frame, available - 1);
  if (first > last)
    throw InputError(
        "", "--frames",
        "first frame " + std::to_string(first) + " is past the last (" + std::to_string(available - 1) + ")");

  std::string attempts;
  std::unique_ptr<GlContext> context = createContext(options.context, &attempts);
  RenderReport report;
  report.backend = context->name();
  report.renderer = context->renderer();
  if (log)
    *log << attempts << "backend: " << report.backend << " (" << report.renderer << ", OpenGL "
         << context->version() << ")\n";

  if (!naming.directory().empty()) std::filesystem::create_directories(naming.directory());
  const bool with_depth =
      std::find(options.formats.begin(), options.formats.end(), ImageFormat::kExr) != options.formats.end();
  {
    FrameRenderer renderer(*context, settings.width, settings.height, settings.samples);
    const SceneModels models = loadSceneModels(renderer, settings.assets);
    report.width = settings.width;
    report.height = settings.height;
    report.samples = settings.samples;

    const int threads = options.encode_threads > 0
                            ? options.encode_threads
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    std::mutex encode_mutex;
    const double cpu_start = processCpuSeconds();
    const auto wall_start = std::chrono::steady_clock::now();
    {
      EncodeQueue queue(threads, threads + 1);
      for (int f = first; f <= last; ++f) {
        const MotionFrame* frame = motion ? &motion->frames[static_cast<std::size_t>(f)] : nullptr;
        const double time = frame ? frame->time : 0.0;
        const FrameScene view = buildFrame(scene, settings, models, frame, time);
        report.triangles = 0;
        for (const DrawItem& item : view.items) report.triangles += renderer.triangleCount(item.model);
        FramePixels* pixels = queue.acquire();
        FrameTimings timings;
        renderer.render(view, with_depth, *pixels, &timings);
        report.draw += timings.draw;
        report.resolve += timings.resolve;
        report.read_back += timings.read_back;
        std::vector<std::string> paths;
        for (ImageFormat format : options.formats) paths.push_back(naming.path(f, format));
        report.files.insert(report.files.end(), paths.begin(), paths.end());
        queue.submit(pixels, [&, paths, formats = options.formats](const FramePixels& p) {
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
        });
        ++report.frames;
      }
      queue.finish();
    }
    report.wall = since(wall_start);
    report.cpu = processCpuSeconds() - cpu_start;
  }
  return report;
}

}  // namespace liondance
