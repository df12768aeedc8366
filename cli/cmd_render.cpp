#include "commands.h"

namespace liondance::cli {

// Registered with its stage's issue; until then the program has no "render" command.
CommandRun addRenderCommand(CLI::App& /*app*/) { return {}; }

}  // namespace liondance::cli
