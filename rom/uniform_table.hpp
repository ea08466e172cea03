#pragma once
// A function sampled on a uniform grid x_i = x0 + i dx, evaluated by Catmull-Rom cubic
// interpolation (exact for quadratics; error O(dx³) near kinks, O(dx⁴)·f'''' where smooth).
// Used to make costly smooth functions of one variable cheap inside the ODE right-hand side.
#include <algorithm>
#include <cmath>
#include <vector>

namespace wec::rom {

// Half-width of the pitch tables about θ_eq (still-water moment, PTO lever), rad: the half turn
// at which a simulation stops as a runaway (Schedule::runaway_excursion), and a margin.
inline constexpr double kPitchTableSpan = 3.141592653589793 + 0.25;

class UniformTable {
 public:
  UniformTable() = default;
  UniformTable(double x0, double dx, std::vector<double> values)
      : x0_(x0), dx_(dx), v_(std::move(values)) {}
  bool empty() const { return v_.empty(); }
  double front() const { return x0_; }
  double back() const { return x0_ + dx_ * static_cast<double>(v_.size() - 1); }
  bool contains(double x) const { return !v_.empty() && x >= front() && x <= back(); }
  std::vector<double>& values() { return v_; }

  double operator()(double x) const {
    const double s = (x - x0_) / dx_;
    const auto n = static_cast<long>(v_.size());
    const long i = static_cast<long>(std::floor(s));
    if (i < 0) return v_.front();
    if (i >= n - 1) return v_.back();
    const double f = s - static_cast<double>(i);
    const double p0 = v_[static_cast<std::size_t>(std::max(i - 1, 0L))];
    const double p1 = v_[static_cast<std::size_t>(i)];
    const double p2 = v_[static_cast<std::size_t>(i + 1)];
    const double p3 = v_[static_cast<std::size_t>(std::min(i + 2, n - 1))];
    return p1 + 0.5 * f *
                    (p2 - p0 + f * (2 * p0 - 5 * p1 + 4 * p2 - p3 + f * (3 * (p1 - p2) + p3 - p0)));
  }

 private:
  double x0_ = 0, dx_ = 1;
  std::vector<double> v_;
};

}  // namespace wec::rom
