#pragma once
// Version of this build, for `wec --version` and the provenance written into every output file.
// Defined in a file generated at configure time, so a new commit recompiles only that file.
#include <string>

namespace wec {
std::string version();         // "0.1.0"
std::string git_commit();      // short hash, or "unknown" outside a git checkout
std::string version_string();  // "0.1.0 (abcdef123456)"
}  // namespace wec
