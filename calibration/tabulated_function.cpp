#include "calibration/tabulated_function.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "calibration/calibration_error.hpp"

namespace wec::calibration {

TabulatedFunction::TabulatedFunction(std::function<double(double)> f, double lo, double hi, int n)
    : f_(std::move(f)), lo_(lo), hi_(hi), step_((hi - lo) / (n - 1)) {
  if (!(hi > lo) || n < 2)
    throw CalibrationError(
        fmt::format("tabulated function: bad grid [{}, {}] with {} points", lo, hi, n));
  const double d = 1e-3 * step_;  // derivative step: well inside a grid cell
  for (int i = 0; i < n; ++i) {
    const double x = lo + i * step_;
    value_.push_back(f_(x));
    slope_.push_back((f_(x + d) - f_(x - d)) / (2 * d));
  }
}

double TabulatedFunction::operator()(double x) const {
  if (!(x >= lo_ && x <= hi_)) return f_(x);
  const double u = (x - lo_) / step_;
  const std::size_t i = std::min(static_cast<std::size_t>(u), value_.size() - 2);
  const double s = u - static_cast<double>(i);
  // cubic Hermite basis on [x_i, x_i+1]
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * value_[i] + (s3 - 2 * s2 + s) * step_ * slope_[i] +
         (-2 * s3 + 3 * s2) * value_[i + 1] + (s3 - s2) * step_ * slope_[i + 1];
}

}  // namespace wec::calibration
