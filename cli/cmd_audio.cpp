// liondance audio [SCENE] [--set POINTER=VALUE]... [--motion motion.json] -o drums.wav [--list]

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "dance.h"
#include "liondance/animator/motion.h"
#include "liondance/animator/motion_io.h"
#include "liondance/audio/drums.h"
#include "liondance/audio/wav.h"
#include "liondance/base/input_error.h"
#include "liondance/base/json.h"
#include "liondance/planner/plan.h"
#include "liondance/planner/scene.h"
#include "scene_input.h"

namespace liondance::cli {

CommandRun addAudioCommand(CLI::App& app) {
  struct Options {
    SceneInput input;
    std::string motion, output;
    bool list = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "audio", "Synthesise the dance's drums, cymbals and gong from its motion (a 48 kHz WAV)");
  addSceneInput(*sub, o->input, true, "Scene file (JSON); default: the built-in default scene");
  sub->add_option("--motion", o->motion,
                  "Motion file (liondance-motion/1.0 to 1.3); default: plan and animate the scene");
  sub->add_option("-o,--output", o->output, "Write the drums here: WAV, 48 kHz, 16-bit stereo")->required();
  sub->add_flag("--list", o->list, "Also print the accented hits, one a line: seconds, what they mark");
  sub->footer(
      "The drum on every beat (the motion's tempo, else 120 bpm from time 0), accents on the events, "
      "a roll into each take-off, a crash on each landing, the gong at the bite (audio/README.md).\n"
      "Exit codes: 0 written, 1 the scene has no plan (nothing written), 2 bad input, 3 a write failed.");
  return [o]() {
    const Scene scene = loadSceneInput(o->input);
    Motion motion;
    if (!o->motion.empty()) {
      motion = loadMotion(o->motion);
      if (motion.scene != scene.name && !o->input.path.empty())
        std::fprintf(stderr, "liondance: warning: %s was made for scene \"%s\", not \"%s\"\n",
                     o->motion.c_str(), motion.scene.c_str(), scene.name.c_str());
    } else {
      Dance dance = planAndAnimate(scene);
      if (!dance.motion) {
        std::fprintf(stderr, "liondance: %s: no plan to animate (%s)\n", sceneLabel(o->input).c_str(),
                     toString(dance.plan.status));
        return kExitNegative;
      }
      motion = std::move(*dance.motion);
    }
    const DrumScore score = scoreDrums(motion);
    const AudioBuffer buffer = synthesiseDrums(score);
    saveWav(o->output, buffer);
    std::size_t take_offs = 0, landings = 0;
    std::string list;
    for (const DrumAccent& a : score.accents) {
      take_offs += a.what.find("take-off") != std::string::npos;
      landings += a.what.find("landing") != std::string::npos;
      if (o->list) {
        char line[64];
        std::snprintf(line, sizeof line, "%10.4f  ", a.time);
        list += line + a.what + "\n";
      }
    }
    char summary[512];
    std::snprintf(
        summary, sizeof summary,
        "drums for %s: %.2f s at %g bpm, %zu accents (%zu take-offs, %zu landings), %zu strokes -> %s\n",
        motion.scene.c_str(), score.duration, score.tempo_bpm, score.accents.size(), take_offs, landings,
        score.hits.size(), o->output.c_str());
    writeStandardOutput(list + summary);
    return kExitOk;
  };
}

}  // namespace liondance::cli
