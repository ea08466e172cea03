#include "calibration/pitch_decay_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "calibration/calibration_error.hpp"

namespace wec::calibration {

std::vector<double> simulate_pitch_decay(const PitchDecayModel& model,
                                         const PitchDecayParameters& p, double theta0,
                                         double omega0, std::span<const double> t,
                                         double max_step) {
  const double total = model.inertia + p.added_inertia;
  if (!(total > 0.0))
    throw CalibrationError(
        fmt::format("pitch decay model: total inertia {} kg·m² is not positive", total));
  if (!(max_step > 0.0))
    throw CalibrationError(fmt::format("pitch decay model: step {} s is not positive", max_step));
  auto rhs = [&](const std::array<double, 2>& y) {
    const double w = y[1];
    const double m = model.hydrostatic_moment(y[0]) - p.linear_damping * w -
                     p.quadratic_damping * w * std::abs(w);
    return std::array<double, 2>{w, m / total};
  };
  std::vector<double> out(t.size());
  if (t.empty()) return out;
  std::array<double, 2> y{theta0, omega0};
  out[0] = theta0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    // RK4 from t[i-1] to t[i] in equal sub-steps no longer than max_step
    const double span = t[i] - t[i - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(span / max_step)));
    const double h = span / n;
    for (int s = 0; s < n; ++s) {
      const auto k1 = rhs(y);
      const auto k2 = rhs({y[0] + 0.5 * h * k1[0], y[1] + 0.5 * h * k1[1]});
      const auto k3 = rhs({y[0] + 0.5 * h * k2[0], y[1] + 0.5 * h * k2[1]});
      const auto k4 = rhs({y[0] + h * k3[0], y[1] + h * k3[1]});
      for (int c = 0; c < 2; ++c) y[c] += h / 6.0 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
    }
    if (!std::isfinite(y[0]) || !std::isfinite(y[1]))
      throw CalibrationError(
          fmt::format("pitch decay model: solution not finite at t = {} s", t[i]));
    out[i] = y[0];
  }
  return out;
}

Equilibrium find_equilibrium(const std::function<double(double)>& hydrostatic_moment,
                             double guess) {
  const double d = 1e-5;
  auto slope = [&](double th) {
    return (hydrostatic_moment(th + d) - hydrostatic_moment(th - d)) / (2 * d);
  };
  double th = guess;
  for (int it = 0; it < 60; ++it) {
    const double m = hydrostatic_moment(th);
    const double k = slope(th);
    if (!(k < 0.0))
      throw CalibrationError(fmt::format(
          "equilibrium: hydrostatic moment not restoring at {} rad (dM/dθ = {} N·m/rad)", th, k));
    const double step = -m / k;
    th += std::clamp(step, -0.05, 0.05);
    if (std::abs(th - guess) > 0.5) break;
    if (std::abs(step) < 1e-13) return {th, -slope(th)};
  }
  throw CalibrationError(
      fmt::format("equilibrium: no M_hs(θ) = 0 within 0.5 rad of {} rad", guess));
}

}  // namespace wec::calibration
