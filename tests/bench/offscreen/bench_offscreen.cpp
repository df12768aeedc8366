// Frames per second of the offscreen stage on the default scene (planned and
// animated once), per back end, size and format, 4x MSAA: the time split into
// draw, resolve, read-back (main thread) and encode (worker threads), the
// end-to-end rate, and wall time against CPU time / cores.
//
//   bench_offscreen [--frames N] [--threads N] [--sizes 640x360,1280x720]
//                   [--formats png,exr] [--backends osmesa,egl] [--png-compression N]

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "liondance/animator/animator.h"
#include "liondance/offscreen/render_job.h"
#include "liondance/planner/scene.h"
#include "liondance/planner/search.h"

namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) out.push_back(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace liondance;
  int frames = 60, threads = 0, png_compression = 1;
  std::vector<std::string> sizes = {"640x360", "1280x720"}, formats = {"png", "exr"},
                           backends = {"osmesa", "egl"};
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
    else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      return 2;
    }
  }
  const Scene scene = loadScene(std::string(LIONDANCE_SCENES_DIR) + "/default.json");
  const Plan plan = planScene(scene);
  const Motion motion = animate(scene, plan, parseAnimationSettings(scene));
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::filesystem::path out = std::filesystem::temp_directory_path() / "liondance_bench_offscreen";
  std::printf("default scene, %d of %zu frames, 4x MSAA, %u hardware threads, PNG zlib level %d\n", frames,
              motion.frames.size(), cores, png_compression);
  std::printf(
      "| back end | size | format | draw ms | resolve ms | read-back ms | encode ms (worker) | fps | wall s "
      "| cpu s | wall / (cpu/cores) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string& backend : backends)
    for (const std::string& size : sizes)
      for (const std::string& format : formats) {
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
        o.last_frame = frames - 1;
        const RenderReport r = renderSequence(scene, &motion, o, nullptr);
        const double n = r.frames;
        std::printf("| %s | %s | %s | %.1f | %.1f | %.1f | %.1f | %.1f | %.2f | %.2f | %.2f |\n",
                    r.backend.c_str(), size.c_str(), format.c_str(), 1e3 * r.draw / n, 1e3 * r.resolve / n,
                    1e3 * r.read_back / n, 1e3 * r.encode / n, r.fps(), r.wall, r.cpu,
                    r.wall / (r.cpu / cores));
        std::fflush(stdout);
      }
  std::filesystem::remove_all(out);
  return 0;
}
