#pragma once
// Subcommands of the liondance program. Each add*Command registers its
// options on `app` and returns the function to run when it was chosen; that
// function returns the exit code. Exit codes: 0 success; 1 the job ran but its
// answer is negative (no path, gave up, images differ); 2 bad input (usage,
// unreadable or invalid files: an InputError); 3 a runtime failure (a back end
// that cannot start, an I/O error while writing).

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace liondance::cli {

using CommandRun = std::function<int()>;

CommandRun addSceneCommand(CLI::App& app);
CommandRun addPlanCommand(CLI::App& app);
CommandRun addAnimateCommand(CLI::App& app);
CommandRun addRenderCommand(CLI::App& app);
CommandRun addCompareCommand(CLI::App& app);  // execs liondance-compare; its own exit codes, 0..6
CommandRun addBatchCommand(CLI::App& app);
CommandRun addAudioCommand(CLI::App& app);

/// Prints `text` on stdout and flushes it, checked: std::runtime_error
/// "cannot write standard output: <the system's reason>" (a full disk, a
/// closed pipe) when it or anything printed before did not get out.
void writeStandardOutput(const std::string& text);

constexpr int kExitOk = 0;
constexpr int kExitNegative = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitRuntime = 3;

}  // namespace liondance::cli
