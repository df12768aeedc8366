#pragma once
// Stopping when told: SIGTERM and SIGINT, what Slurm and Kubernetes send on
// preemption or a time limit, and Ctrl-C.
//
// Long runs (render, batch) install the polling handlers: the first signal
// only records itself in an atomic (async-signal-safe); the run polls
// stopSignal() between units of work, finishes or drops the one in hand and
// exits with 128 + the signal (143 for SIGTERM, 130 for SIGINT). A second
// signal ends the process at once: it removes this process's temporaries in
// progress (atomic_file.h) and exits with 128 + the signal.
//
// Short runs (plan, animate, scene) install the exiting handlers: the first
// signal does what the second does above.

namespace liondance {

/// SIGTERM and SIGINT recorded for stopSignal(); a second one exits at once.
void installStopHandlers();

/// SIGTERM and SIGINT remove this process's temporaries and exit with
/// 128 + the signal, with a line on stderr.
void installExitHandlers();

/// The first stop signal received since installStopHandlers(), or 0.
int stopSignal();

/// Records `signal` as if it had been received (for tests).
void requestStop(int signal);

/// "SIGTERM", "SIGINT", else "a signal" (for messages; not for handlers).
const char* stopSignalName(int signal);

}  // namespace liondance
