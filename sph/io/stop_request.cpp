#include "sph/io/stop_request.hpp"

#include <signal.h>
#include <time.h>

#include <atomic>
#include <csignal>

namespace wec::sph::io {

namespace {
// The one process-wide mutable state in wecsph (see stop_request.hpp): a signal handler can only
// reach objects with static storage, and only lock-free atomics are safe to touch from it.
volatile std::sig_atomic_t g_stop_signal = 0;
std::atomic<long long> g_first_ms{0};  // CLOCK_MONOTONIC time of the first signal
static_assert(std::atomic<long long>::is_always_lock_free);  // so a handler may touch it

// A repeat within this window is the same request delivered twice: Ctrl-C reaches the whole
// process group, and a parent wec (calibrate, spotcheck, study) passes the signal on as well.
constexpr long long kRepeatWindowMs = 1000;

long long monotonic_ms() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);  // async-signal-safe (POSIX)
  return static_cast<long long>(t.tv_sec) * 1000 + t.tv_nsec / 1000000;
}

extern "C" void on_stop_signal(int sig) {
  const long long now = monotonic_ms();
  if (g_stop_signal == sig) {
    if (now - g_first_ms.load() <= kRepeatWindowMs) return;
    std::signal(sig, SIG_DFL);  // asked again later: stop now, the default way
    std::raise(sig);
    return;
  }
  g_first_ms.store(now);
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
