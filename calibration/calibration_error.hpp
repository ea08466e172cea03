#pragma once
// The one exception type of the calibration library: bad records, failed fits, plan errors that
// are not input-syntax errors. what() is one line that starts with what failed.
#include <stdexcept>

namespace wec::calibration {

class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace wec::calibration
