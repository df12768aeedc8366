#include "liondance/base/stop_signal.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

#include "liondance/base/atomic_file.h"

namespace liondance {
namespace {

static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may only touch lock-free atomics");

std::atomic<int> g_signal{0};

/// write(2) of a literal, ignoring the result (nothing else is safe here).
void say(const char* text) {
  const ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

[[noreturn]] void removeTemporariesAndExit(int signal) {
  removeOwnTemporaries();
  say(signal == SIGINT ? "liondance: stopped by SIGINT\n" : "liondance: stopped by SIGTERM\n");
  ::_exit(128 + signal);
}

extern "C" void onStopSignal(int signal) {
  int none = 0;
  if (!g_signal.compare_exchange_strong(none, signal)) removeTemporariesAndExit(signal);  // the second
}

extern "C" void onExitSignal(int signal) { removeTemporariesAndExit(signal); }

void install(void (*handler)(int)) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  // Restarted system calls: libraries underneath (GL, zlib, OpenEXR) need
  // not know about EINTR; the run polls the flag instead.
  action.sa_flags = SA_RESTART;
  ::sigaction(SIGTERM, &action, nullptr);
  ::sigaction(SIGINT, &action, nullptr);
}

}  // namespace

void installStopHandlers() { install(onStopSignal); }

void installExitHandlers() { install(onExitSignal); }

int stopSignal() { return g_signal.load(); }

void requestStop(int signal) { g_signal.store(signal); }

const char* stopSignalName(int signal) {
  if (signal == SIGTERM) return "SIGTERM";
  if (signal == SIGINT) return "SIGINT";
  return "a signal";
}

}  // namespace liondance
