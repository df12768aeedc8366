// liondance compare A B [--fail T] [--failpercent P] [--warn T] [--warnpercent P] [--hardfail T]
//   [--diff OUT] [--json report.json] [--report DIR]
// Runs the helper program liondance-compare (compare/) with the same
// arguments: only the helper links OpenImageIO, so this program stays lean.
// The helper is found beside this program's executable (the build tree and
// the installed bin/ folder alike). Its exit codes are compare's own: 0 pass,
// 1 warn, 2 fail, 3 different sizes, 4 a file missing or unreadable, 5 usage,
// 6 an output (--diff, --json, the --report page) not written.

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "commands.h"

namespace liondance::cli {

CommandRun addCompareCommand(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("compare",
                                     "Compare rendered frames (images, folders or out/lion_####.png "
                                     "patterns); see liondance compare --help");
  // Every argument after "compare", --help included, goes to the helper unparsed.
  sub->prefix_command();
  sub->set_help_flag();
  return [sub]() {
    std::error_code error;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) {
      std::fprintf(stderr,
                   "liondance: cannot run liondance-compare: cannot find this program (/proc/self/exe: %s)\n",
                   error.message().c_str());
      return kExitRuntime;
    }
    const std::string helper = (self.parent_path() / "liondance-compare").string();
    if (::access(helper.c_str(), X_OK) != 0) {
      std::fprintf(stderr, "liondance: cannot run liondance-compare: not found beside %s\n", self.c_str());
      return kExitRuntime;
    }
    // The helper names itself "liondance compare" in its messages and help.
    std::vector<std::string> arguments{"liondance compare"};
    for (const std::string& argument : sub->remaining()) arguments.push_back(argument);
    std::vector<char*> argv;
    for (std::string& argument : arguments) argv.push_back(argument.data());
    argv.push_back(nullptr);
    std::fflush(nullptr);
    ::execv(helper.c_str(), argv.data());
    std::fprintf(stderr, "liondance: cannot run %s: %s\n", helper.c_str(), std::strerror(errno));
    return kExitRuntime;
  };
}

}  // namespace liondance::cli
