#include "tools/wec/child_stop.hpp"

#include <signal.h>

#include <atomic>
#include <csignal>

namespace wec::cli {

namespace {
constexpr int kSlots = 64;
std::atomic<pid_t> g_children[kSlots];  // 0: free
volatile std::sig_atomic_t g_signal = 0;
static_assert(std::atomic<pid_t>::is_always_lock_free);  // touched by the handler

extern "C" void pass_on(int sig) {
  g_signal = sig;
  for (auto& c : g_children) {
    const pid_t pid = c.load();
    if (pid > 0) ::kill(pid, sig);  // kill() is async-signal-safe
  }
}
}  // namespace

void pass_stop_signals_to_children() {
  struct sigaction action = {};
  action.sa_handler = pass_on;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // waitpid and writes resume
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int register_child(pid_t pid) {
  for (int s = 0; s < kSlots; ++s) {
    pid_t free = 0;
    if (g_children[s].compare_exchange_strong(free, pid)) {
      if (const int sig = g_signal) ::kill(pid, sig);  // it arrived between fork and here
      return s;
    }
  }
  return -1;
}

void release_child(int slot) {
  if (slot >= 0 && slot < kSlots) g_children[slot].store(0);
}

int stop_signal_received() {
  return static_cast<int>(g_signal);
}

}  // namespace wec::cli
