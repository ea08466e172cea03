#include "sph/io/stop_request.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <thread>

namespace wec::sph::io {
namespace {

// Each case runs in a child process, so the test binary's own signal handling stays untouched.
template <class F>
int in_child(F body) {
  const pid_t pid = fork();
  if (pid == 0) ::_exit(body());
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

TEST(StopRequest, SigtermAndSigintSetTheFlag) {
  for (int sig : {SIGTERM, SIGINT}) {
    const int status = in_child([sig] {
      install_stop_handlers();
      if (stop_requested()) return 1;
      ::raise(sig);
      if (!stop_requested() || stop_signal() != sig) return 2;
      clear_stop_request();
      return stop_requested() ? 3 : 0;
    });
    ASSERT_TRUE(WIFEXITED(status)) << sig;
    EXPECT_EQ(WEXITSTATUS(status), 0) << sig;
  }
}

TEST(StopRequest, ASecondSignalAfterASecondStopsAtOnce) {
  const int status = in_child([] {
    install_stop_handlers();
    ::raise(SIGINT);
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    ::raise(SIGINT);
    return 0;  // not reached
  });
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGINT);
}

// Ctrl-C reaches a `wec run` both from the terminal and from the `wec calibrate` that started it:
// the two copies are one request, and the run still stops cleanly.
TEST(StopRequest, TheSameSignalTwiceAtOnceIsOneRequest) {
  const int status = in_child([] {
    install_stop_handlers();
    ::raise(SIGTERM);
    ::raise(SIGTERM);
    return stop_signal() == SIGTERM ? 0 : 1;
  });
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace wec::sph::io
