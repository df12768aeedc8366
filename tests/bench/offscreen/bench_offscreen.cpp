// Frames per second of the offscreen stage on the default scene (planned and
// animated once), per back end, size and format, 4x MSAA: the time split into
// draw, resolve, read-back (main thread) and encode (worker threads), the
// end-to-end rate, and wall time against CPU time / cores.
//
//   bench_offscreen [--frames N] [--threads N] [--sizes 640x360,1280x720]
//                   [--formats png,exr] [--backends osmesa,egl] [--png-compression N]
//                   [--looks full,plain]
//
// The full look is the scene's (the sun's shadow map on); the plain look is
// the same with `render.light.shadows: false`.
//
// `bench_offscreen --encoders 1280x720` times the encoders alone instead, on
// one thread: frame 150 of the default scene drawn once, then each PNG level
// and EXR compression encoded in memory (median of 5) with the file's size.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "frame_image.h"
#include "frame_renderer.h"
#include "liondance/animator/animator.h"
#include "liondance/offscreen/render_job.h"
#include "liondance/offscreen/render_settings.h"
#include "liondance/offscreen/scene_view.h"
#include "liondance/planner/scene.h"
#include "liondance/planner/search.h"

namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) out.push_back(item);
  return out;
}

/// Milliseconds of `encode` (median of 5) and the bytes it gave.
template <typename Encode>
std::pair<double, std::size_t> timeEncoder(Encode&& encode) {
  std::vector<double> ms;
  std::size_t bytes = 0;
  for (int i = 0; i < 5; ++i) {
    const auto start = std::chrono::steady_clock::now();
    bytes = encode().size();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  return {ms[2], bytes};
}

void benchEncoders(const liondance::Scene& scene, const liondance::Motion& motion, const std::string& size) {
  using namespace liondance;
  RenderSettings settings = parseRenderSettings(scene);
  const std::size_t x = size.find('x');
  settings.width = std::atoi(size.substr(0, x).c_str());
  settings.height = std::atoi(size.substr(x + 1).c_str());
  std::unique_ptr<GlContext> context = createContext(ContextRequest{});
  FramePixels frame;
  {
    FrameRenderer renderer(*context, settings.width, settings.height, settings.samples);
    const SceneModels models = loadSceneModels(renderer, settings.assets);
    const std::size_t i = std::min<std::size_t>(150, motion.frames.size() - 1);
    renderer.render(buildFrame(scene, settings, models, &motion.frames[i], cameraTrack(settings, &motion)[i]),
                    true, frame);
  }
  std::printf("encoders on one %s frame of the default scene, one thread, median of 5\n", size.c_str());
  std::printf("| encoder | ms | bytes |\n|---|---|---|\n");
  for (int level : {0, 1, 6, 9}) {
    const auto [ms, bytes] = timeEncoder([&] { return encodePng(frame, level); });
    std::printf("| PNG level %d, up filter | %.1f | %zu |\n", level, ms, bytes);
  }
  for (const char* name : {"none", "rle", "zip", "piz"}) {
    const ExrCompression compression = parseExrCompression(name, "compression");
    const auto [ms, bytes] = timeEncoder([&] { return encodeExr(frame, compression); });
    std::printf("| EXR %s | %.1f | %zu |\n", name, ms, bytes);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace liondance;
  int frames = 60, threads = 0, png_compression = 1;
  std::vector<std::string> sizes = {"640x360", "1280x720"}, formats = {"png", "exr"},
                           backends = {"osmesa", "egl"}, looks = {"full", "plain"};
  std::string encoders;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--frames")
      frames = std::atoi(value.c_str());
    else if (key == "--threads")
      threads = std::atoi(value.c_str());
    else if (key == "--png-compression")
      png_compression = std::atoi(value.c_str());
    else if (key == "--sizes")
      sizes = split(value);
    else if (key == "--formats")
      formats = split(value);
    else if (key == "--backends")
      backends = split(value);
    else if (key == "--looks")
      looks = split(value);
    else if (key == "--encoders")
      encoders = value;
    else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      return 2;
    }
  }
  const Scene scene = loadScene(std::string(LIONDANCE_SCENES_DIR) + "/default.json");
  const Plan plan = planScene(scene);
  const Motion motion = animate(scene, plan, parseAnimationSettings(scene));
  if (!encoders.empty()) {
    benchEncoders(scene, motion, encoders);
    return 0;
  }
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "liondance_bench_offscreen";
  std::printf("default scene, %d of %zu frames, 4x MSAA, %u hardware threads, PNG zlib level %d\n", frames,
              motion.frames.size(), cores, png_compression);
  std::printf(
      "| back end | look | size | format | draw ms | resolve ms | read-back ms | encode ms (worker) | fps | "
      "wall s "
      "| cpu s | wall / (cpu/cores) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& backend : backends)
    for (const std::string& look : looks)
      for (const std::string& size : sizes)
        for (const std::string& format : formats) {
          Scene looked = scene;
          looked.render["light"]["shadows"] = look != "plain";
          std::filesystem::remove_all(out);
          RenderOptions o;
          o.context.backend = parseBackend(backend, "--backends");
          o.formats = parseFormats(format, "--formats");
          o.output = out.string();
          o.render.samples = 4;
          const std::size_t x = size.find('x');
          o.render.width = std::atoi(size.substr(0, x).c_str());
          o.render.height = std::atoi(size.substr(x + 1).c_str());
          o.encode_threads = threads;
          o.png_compression = png_compression;
          o.frames = "0:" + std::to_string(frames - 1);
          const RenderReport r = renderSequence(looked, &motion, o, nullptr);
          const double n = r.frames;
          std::printf("| %s | %s | %s | %s | %.1f | %.1f | %.1f | %.1f | %.1f | %.2f | %.2f | %.2f |\n",
                      r.backend.c_str(), look.c_str(), size.c_str(), format.c_str(), 1e3 * r.draw / n,
                      1e3 * r.resolve / n, 1e3 * r.read_back / n, 1e3 * r.encode / n, r.fps(), r.wall, r.cpu,
                      r.wall / (r.cpu / cores));
          std::fflush(stdout);
        }
  std::filesystem::remove_all(out);
  return 0;
}
