#pragma once
// The one exception type of sph/io: a file could not be written, read, or has the wrong layout.
#include <stdexcept>

namespace wec::sph::io {

// what() is one line that starts with what failed, e.g. "run.h5: cannot open ...: reason".
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace wec::sph::io
