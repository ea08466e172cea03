#pragma once
// `wec run SCENE --out DIR [--threads N]` as a child process of this executable, for the
// commands that make SPH runs (calibrate, spotcheck, study). The child's progress lines and
// messages go to DIR/run.log (appended, so a resumed run continues it): `tail -f` it to follow a
// long run; a failure quotes its last lines.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "calibration/calibration_error.hpp"
#include "calibration/run_store.hpp"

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

// Throws CalibrationError when the run fails.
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
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      throw calibration::CalibrationError(fmt::format(
          "SPH run 'wec run {} {} {}' failed (status {}); the end of {}:{}", scene,
          resume ? "--resume" : "--out", out, WIFEXITED(status) ? WEXITSTATUS(status) : -1, log,
          calibration::last_lines(log, 5)));
  };
}

}  // namespace wec::cli
