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
//
// `bench_offscreen --green ROUNDS [--frames N] [--sizes WxH] [--backends B]`
// times the green's cost (issue 22: a routine renders at most 5 % slower per
// frame than a plain travel of the same length): the default scene's motion
// with its green (a routine's, around its bite; or, for a scene without one,
// a made-up green and 40 leaves, tests/green_fixture.h: hung above the lion's
// head where it bites, the spray on the floor under it) against the same
// frames without: each frame drawn with and without the green in turn
// (so that a shared machine's load falls on both alike), ROUNDS times, for
// the scene's follow camera and a fixed one that sees the whole stage; each
// frame's fastest draw + resolve + read-back of the rounds (glFinish'd, the
// display output), their mean and the ratio, per third of the frames and
// over all. Encoding is left out: it costs both alike, so the ratio is the
// draw's, the larger one.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../../green_fixture.h"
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

void benchGreen(const liondance::Scene& scene, const liondance::Motion& motion, int rounds, int frames,
                const std::string& size, const std::string& backend) {
  using namespace liondance;
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(frames), motion.frames.size());
  // A routine's own green (motion 1.3): the n frames from a third of them
  // before its bite; else a made-up one (tests/green_fixture.h) over the
  // first n frames. Against the same frames without any green.
  const bool own = motion.green_rod.has_value();
  std::size_t first = 0;
  for (const MotionEvent& e : motion.events)
    if (own && e.type == "bite") {
      first = std::max<std::size_t>(static_cast<std::size_t>(e.frame), n / 3) - n / 3;
      break;
    }
  first = std::min(first, motion.frames.size() - n);
  Motion green = motion;
  green.frames.assign(motion.frames.begin() + static_cast<std::ptrdiff_t>(first),
                      motion.frames.begin() + static_cast<std::ptrdiff_t>(first + n));
  Motion plain = green;
  plain.green_rod.reset();
  for (MotionFrame& f : plain.frames) {
    f.green.reset();
    f.leaves.clear();
  }
  if (!own) {
    // Hung 0.35 m above the head where it bites (a third of the way in), the
    // leaves landing on the floor under the head where they are spat.
    green = plain;
    const glm::dvec3 bite = plain.frames[n / 3].lion_head.position;
    const glm::dvec3 spit = plain.frames[2 * n / 3].lion_head.position;
    test::addGreen(green, bite.x, bite.y, bite.z + 0.35, 40, glm::dvec2(spit), 0.6);
  }
  std::size_t leaves = 0;
  for (const MotionFrame& f : green.frames) leaves = std::max(leaves, f.leaves.size());
  std::printf(
      "the green's cost: default scene, frames %zu..%zu with %s (%zu leaves), %s, 4x MSAA, display output "
      "(PNG); each frame drawn with and without the green in turn, %d rounds; ms per frame (glFinish'd "
      "draw + resolve + read-back, each frame's fastest of the rounds)\n",
      first, first + n - 1,
      own ? "the routine's green (its bite a third of the way in)"
          : "a made-up green (it hangs in the first third, is chewed in the second, its leaves lie in the "
            "last)",
      leaves, size.c_str(), rounds);
  std::printf(
      "| camera | part | plain ms | green ms | ratio | triangles plain / green "
      "|\n|---|---|---|---|---|---|\n");
  const std::size_t x = size.find('x');
  RenderSettings base = parseRenderSettings(scene);
  base.width = std::atoi(size.substr(0, x).c_str());
  base.height = std::atoi(size.substr(x + 1).c_str());
  base.samples = 4;
  ContextRequest request;
  request.backend = parseBackend(backend, "--backends");
  std::unique_ptr<GlContext> context = createContext(request);
  ColorOutputs outputs;
  outputs.display = true;
  outputs.linear = false;
  FrameRenderer renderer(*context, base.width, base.height, base.samples, outputs);
  const SceneModels models = loadSceneModels(renderer, base.assets, true);
  for (const char* mode : {"follow", "fixed"}) {
    RenderSettings settings = base;
    if (std::string(mode) == "fixed") {
      Scene fixed = scene;
      fixed.render["camera"] = {{"mode", "fixed"}};
      settings = parseRenderSettings(fixed);
      settings.width = base.width;
      settings.height = base.height;
      settings.samples = base.samples;
    }
    const std::vector<Camera> cameras = cameraTrack(settings, &plain);
    // Each frame's time is its fastest of the rounds (a load burst on a
    // shared machine only ever adds); then summed per third of the motion
    // (hanging, chewed, spat) and over all.
    std::vector<double> fastest[2] = {std::vector<double>(n, 1e300), std::vector<double>(n, 1e300)};
    std::size_t triangles[4][2] = {};
    FramePixels pixels;
    for (int r = 0; r < rounds; ++r)
      for (std::size_t i = 0; i < n; ++i)
        for (int k = 0; k < 2; ++k) {
          const Motion& m = k == 0 ? plain : green;
          const FrameScene view = buildFrame(scene, settings, models, &m.frames[i], cameras[i],
                                             m.green_rod ? &*m.green_rod : nullptr);
          FrameTimings t;
          renderer.render(view, false, pixels, &t);
          fastest[k][i] = std::min(fastest[k][i], 1e3 * (t.draw + t.resolve + t.read_back));
          if (r == 0)
            for (std::size_t part : {std::min<std::size_t>(2, 3 * i / n), std::size_t{3}})
              triangles[part][k] += t.triangles;
        }
    double ms[4][2] = {};
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 2; ++k)
        for (std::size_t part : {std::min<std::size_t>(2, 3 * i / n), std::size_t{3}})
          ms[part][k] += fastest[k][i];
    const char* parts[4] = {"1st third", "2nd third", "3rd third", "all"};
    for (int p = 0; p < 4; ++p) {
      const double frames_in = p == 3 ? static_cast<double>(n) : static_cast<double>(n) / 3.0;
      const double count = frames_in;
      std::printf("| %s | %s | %.2f | %.2f | %.3f | %.0f / %.0f |\n", mode, parts[p], ms[p][0] / count,
                  ms[p][1] / count, ms[p][1] / ms[p][0], static_cast<double>(triangles[p][0]) / frames_in,
                  static_cast<double>(triangles[p][1]) / frames_in);
    }
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace liondance;
  int frames = 60, threads = 0, png_compression = 1;
  std::vector<std::string> sizes = {"640x360", "1280x720"}, formats = {"png", "exr"},
                           backends = {"osmesa", "egl"}, looks = {"full", "plain"};
  std::string encoders;
  int green_rounds = 0;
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
    else if (key == "--green")
      green_rounds = std::atoi(value.c_str());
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
  if (green_rounds > 0) {
    benchGreen(scene, motion, green_rounds, frames, sizes.front(), backends.front());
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
