#pragma once
// `wec run SCENE --out DIR [--threads N] --quiet` as a child process of this executable, for the
// commands that make SPH runs (calibrate, spotcheck, study).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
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

// Throws CalibrationError when the run fails. `extra` is appended to the command line (not to a
// resumed run's: it continues with the options it was started with).
inline calibration::RunLauncher sph_launcher(int threads, std::vector<std::string> extra = {}) {
  return [exe = own_executable(), threads, extra](const std::string& scene, const std::string& out,
                                                  bool resume) {
    std::vector<std::string> args{exe, "run", scene, resume ? "--resume" : "--out", out, "--quiet"};
    if (threads > 0) {
      args.push_back("--threads");
      args.push_back(std::to_string(threads));
    }
    if (!resume) args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw calibration::CalibrationError("cannot start an SPH run");
    if (pid == 0) {
      execv(argv[0], argv.data());
      _exit(127);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      throw calibration::CalibrationError(fmt::format(
          "SPH run 'wec run {} {} {}' failed (status {})", scene, resume ? "--resume" : "--out",
          out, WIFEXITED(status) ? WEXITSTATUS(status) : -1));
  };
}

}  // namespace wec::cli
