#pragma once
// A smooth scalar function sampled once on a uniform grid and evaluated by cubic Hermite
// interpolation (slopes by central differences of the function itself): the ROM's exact
// hydrostatic moment costs microseconds per call, and a free-decay fit calls it tens of millions
// of times. Outside the grid the original function is called.
#include <functional>
#include <vector>

namespace wec::calibration {

class TabulatedFunction {
 public:
  // Samples f at n >= 2 points over [lo, hi] (and f' by central differences of step `h`).
  TabulatedFunction(std::function<double(double)> f, double lo, double hi, int n);
  double operator()(double x) const;
  double lo() const { return lo_; }
  double hi() const { return hi_; }

 private:
  std::function<double(double)> f_;
  double lo_, hi_, step_;
  std::vector<double> value_, slope_;
};

}  // namespace wec::calibration
