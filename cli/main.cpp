// liondance: plans, animates and renders a Chinese lion dance on
// plum-blossom poles, headless, frame by frame.

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "commands.h"
#include "flags.h"
#include "liondance/base/input_error.h"
#include "liondance/base/stop_signal.h"
#include "liondance/base/version.h"

namespace liondance::cli {

void writeStandardOutput(const std::string& text) {
  errno = 0;
  if ((text.empty() || std::fputs(text.c_str(), stdout) >= 0) && std::fflush(stdout) == 0 &&
      !std::ferror(stdout))
    return;
  const int error = errno;
  throw std::runtime_error(std::string("cannot write standard output: ") +
                           (error != 0 ? std::strerror(error) : "write error"));
}

}  // namespace liondance::cli

int main(int argc, char** argv) {
  using namespace liondance::cli;
  CLI::App app{"liondance: plans, animates and renders a lion dance on plum-blossom poles"};
  app.require_subcommand(1, 1);
  app.set_version_flag("--version", std::string("liondance ") + liondance::kVersion);

  std::vector<std::pair<CLI::App*, CommandRun>> commands;
  // Each add*Command registers at most one subcommand; pair it with its run.
  auto add = [&](CommandRun run) {
    const auto all = app.get_subcommands([](const CLI::App*) { return true; });
    if (run && !all.empty()) commands.emplace_back(all.back(), std::move(run));
  };
  add(addSceneCommand(app));
  add(addPlanCommand(app));
  add(addAnimateCommand(app));
  add(addRenderCommand(app));
  add(addCompareCommand(app));
  add(addBatchCommand(app));
  add(addAudioCommand(app));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  // SIGTERM and SIGINT remove the temporaries of writes in progress and exit
  // 128 + the signal; render and batch poll for them instead (stop_signal.h).
  liondance::installExitHandlers();
  int code = kExitBadInput;
  try {
    for (auto& [sub, run] : commands)
      if (sub->parsed()) {
        code = run();
        break;
      }
    writeStandardOutput("");  // what is still buffered: a full disk or a closed pipe is a failed write
  } catch (const liondance::InputError& e) {
    std::fprintf(stderr, "liondance: error: %s\n", withFlags(e).what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "liondance: failed: %s\n", e.what());
    return kExitRuntime;
  }
  return code;
}
