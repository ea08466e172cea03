#include "calibration/convergence.hpp"

#include <algorithm>
#include <cmath>

namespace wec::calibration {

double observed_order(double h1, double h2, double h3, double f1, double f2, double f3) {
  const double e21 = f2 - f1, e32 = f3 - f2;
  if (e21 == 0 || e32 == 0 || e32 / e21 < 0) return std::nan("");
  const double r21 = h2 / h1, r32 = h3 / h2;
  const double l = std::log(e32 / e21);
  double p = l / std::log(r21);
  for (int i = 0; i < 200; ++i) {
    const double q = std::log((std::pow(r21, p) - 1) / (std::pow(r32, p) - 1));
    const double next = std::abs(l + q) / std::log(r21);
    if (!std::isfinite(next)) return std::nan("");
    if (std::abs(next - p) < 1e-12) return next;
    p = next;
  }
  return p;
}

bool Extrapolation::valid() const {
  return std::isfinite(value) && std::isfinite(uncertainty);
}

Extrapolation richardson(double h1, double h2, double h3, double f1, double f2, double f3) {
  Extrapolation e;
  e.order = observed_order(h1, h2, h3, f1, f2, f3);
  const double gain = std::pow(h2 / h1, e.order) - 1;  // NaN propagates
  e.value = f1 + (f1 - f2) / gain;
  e.uncertainty = 1.25 * std::abs(e.value - f1);
  if (!std::isfinite(e.order) || !e.valid()) e.value = e.uncertainty = std::nan("");
  return e;
}

Extrapolation limit_of(double h1, double h2, double h3, double f1, double f2, double f3) {
  Extrapolation e = richardson(h1, h2, h3, f1, f2, f3);
  if (e.valid() && e.order >= kMinExtrapolationOrder * (1 - 1e-9)) return e;  // 1e-9: round-off
  if (std::isfinite(e.order)) {  // monotone, but too slowly to extrapolate from
    e.value = e.uncertainty = std::nan("");
    return e;
  }
  const auto [lo, hi] = std::minmax({f1, f2, f3});
  e.order = std::nan("");
  e.value = 0.5 * (lo + hi);
  e.uncertainty = 0.5 * (hi - lo);
  return e;
}

double spacing_for_tolerance(double h1, double f1, const Extrapolation& e, double tol) {
  const double err = std::abs(f1 - e.value), allowed = tol * std::abs(e.value);
  if (!e.valid() || !(e.order > 0) || !(err > allowed)) return std::nan("");
  return h1 * std::pow(allowed / err, 1.0 / e.order);
}

CostScaling cost_at_spacing(double h1, double c1, double h2, double c2, double h) {
  CostScaling s{std::nan(""), std::nan("")};
  if (!(c1 > c2) || !(c2 > 0) || !(h2 > h1) || !(h1 > 0) || !(h > 0)) return s;
  s.exponent = std::log(c1 / c2) / std::log(h2 / h1);
  s.value = c1 * std::pow(h1 / h, s.exponent);
  return s;
}

}  // namespace wec::calibration
