#pragma once
// A stop signal (SIGINT, SIGTERM) sent to a `wec` that runs `wec run` children (calibrate,
// spotcheck, study) is passed on to those children, so `kill PID` of the parent stops its runs
// cleanly (each writes its checkpoint) instead of leaving them running as orphans. The parent
// then waits for them and exits 128 + the signal; the same command continues the runs.
// Like sph/io/stop_request.hpp this is process-wide by nature: a signal handler can reach only
// objects with static storage.
#include <sys/types.h>

#include <stdexcept>
#include <string>

namespace wec::cli {

// Installs the passing-on handlers (idempotent; replaces the default "terminate" action).
void pass_stop_signals_to_children();

// While a child is registered a stop signal is sent on to it; a signal that came before the
// registration is sent at once. Returns the slot to release, or -1 when every slot is taken
// (the child then gets no signal from us; 64 slots, one per concurrent run).
int register_child(pid_t pid);
void release_child(int slot);

// The stop signal that arrived since the handlers were installed (0: none).
int stop_signal_received();

// Thrown by the `wec run` launcher when the run ended because a stop signal was passed on.
struct RunsStopped : std::runtime_error {
  RunsStopped(int sig, const std::string& what) : std::runtime_error(what), signal(sig) {}
  int signal;
};

}  // namespace wec::cli
