#include "sph/io/stop_request.hpp"

#include <signal.h>

#include <csignal>

namespace wec::sph::io {

namespace {
// The one process-wide mutable state in wecsph (see stop_request.hpp): a signal handler can only
// reach objects with static storage, and only lock-free atomics are safe to touch from it.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void on_stop_signal(int sig) {
  if (g_stop_signal == sig) {  // asked twice: stop now, the default way
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_stop_signal = sig;
}
}  // namespace

void install_stop_handlers() {
  struct sigaction action = {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // an interrupted write() resumes instead of failing
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool stop_requested() {
  return g_stop_signal != 0;
}
int stop_signal() {
  return static_cast<int>(g_stop_signal);
}
void clear_stop_request() {
  g_stop_signal = 0;
}

}  // namespace wec::sph::io
