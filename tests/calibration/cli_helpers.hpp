#pragma once
// Test helpers for the `wec` command tests: read a file, run the built executable.
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace wec::calibration::clitest {

inline std::string read(const std::string& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs `wec ARGS` with stdout and stderr to `out`; returns the exit status.
inline int run_wec(const std::string& args, const std::string& out) {
  const int rc =
      std::system((std::string(WECSPH_WEC_EXE) + " " + args + " > " + out + " 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// The number after "key": in a flat JSON text (the first occurrence after `from`); NaN if absent.
inline double json_number(const std::string& json, const std::string& key, std::size_t from = 0) {
  const auto at = json.find("\"" + key + "\": ", from);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(json.c_str() + at + key.size() + 4, nullptr);
}

}  // namespace wec::calibration::clitest
