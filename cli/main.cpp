// liondance: plans, animates and renders a Chinese lion dance on
// plum-blossom poles, headless, frame by frame.

#include <cstdio>
#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "commands.h"
#include "liondance/base/input_error.h"
#include "liondance/base/version.h"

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

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    for (auto& [sub, run] : commands)
      if (sub->parsed()) return run();
  } catch (const liondance::InputError& e) {
    std::fprintf(stderr, "liondance: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "liondance: failed: %s\n", e.what());
    return kExitRuntime;
  }
  return kExitBadInput;
}
