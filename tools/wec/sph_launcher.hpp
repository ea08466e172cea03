#pragma once
// `wec run SCENE --out DIR [--threads N]` as a child process of this executable, for the
// commands that make SPH runs (calibrate, spotcheck, study). The child's progress lines and
// messages go to DIR/run.log (appended, so a resumed run continues it): `tail -f` it to follow a
// long run; a failure quotes its last lines. A SIGINT/SIGTERM sent to this process is passed on
// to the child (child_stop.hpp): it checkpoints and ends, and the launcher throws RunsStopped.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "calibration/calibration_error.hpp"
#include "calibration/run_store.hpp"
#include "tools/wec/child_stop.hpp"

namespace wec::cli {

inline std::string own_executable() {
  std::error_code ec;
  std::string p = std::filesystem::read_symlink("/proc/self/exe", ec).string();
  if (ec) return "wec";
  // rebuilt while running: the link names the old, unlinked file; the new one is at that path
  const std::string deleted = " (deleted)";
  if (p.size() > deleted.size() && p.ends_with(deleted)) p.resize(p.size() - deleted.size());
  return p;
}

// Throws CalibrationError when the run fails, RunsStopped when a stop signal ended it.
inline calibration::RunLauncher sph_launcher(int threads) {
  return [exe = own_executable(), threads](const std::string& scene, const std::string& out,
                                           bool resume) {
    std::vector<std::string> args{exe, "run", scene, resume ? "--resume" : "--out", out};
    if (threads > 0) {
      args.push_back("--threads");
      args.push_back(std::to_string(threads));
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    const std::string log = (std::filesystem::path(out) / "run.log").string();
    pass_stop_signals_to_children();
    if (const int sig = stop_signal_received())  // stopped while an earlier run ended
      throw RunsStopped(sig,
                        fmt::format("stopped by signal {} before 'wec run {}' began", sig, scene));
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw calibration::CalibrationError("cannot start an SPH run");
    if (pid == 0) {
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (fd >= 0) {
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
        close(fd);
      }
      execv(argv[0], argv.data());
      _exit(127);
    }
    const int slot = register_child(pid);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    release_child(slot);
    if (const int sig = stop_signal_received())
      throw RunsStopped(
          sig, fmt::format("stopped by signal {}, passed on to the SPH runs it had started, "
                           "which checkpointed and ended (one of them: 'wec run {} {} {}', its "
                           "log {}); the same command continues them",
                           sig, scene, resume ? "--resume" : "--out", out, log));
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      throw calibration::CalibrationError(fmt::format(
          "SPH run 'wec run {} {} {}' failed (status {}); the end of {}:{}", scene,
          resume ? "--resume" : "--out", out, WIFEXITED(status) ? WEXITSTATUS(status) : -1, log,
          calibration::last_lines(log, 5)));
  };
}

}  // namespace wec::cli
