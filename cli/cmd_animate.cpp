#include "commands.h"

namespace liondance::cli {

// Registered with its stage's issue; until then the program has no "animate" command.
CommandRun addAnimateCommand(CLI::App& /*app*/) { return {}; }

}  // namespace liondance::cli
