#include "rom/pto.hpp"

#include <cmath>
#include <vector>

#include "common/pto/end_stop.hpp"

namespace wec::rom {

Pto::Pto(const PtoSpec& spec, const geometry::DeviceGeometry& geometry, double theta_eq,
         bool linearised, double hydrostatic_stiffness)
    : spec_(spec), geometry_(geometry), theta_eq_(theta_eq), linearised_(linearised) {
  lever_eq_ = spec_.kind == PtoKind::Rotary ? 1.0 : geometry_.pto_lever(theta_eq_);
  // automatic end-stop stiffness: 100 times the hydrostatic one, stiff but still resolvable
  stop_k_ = spec_.end_stop_stiffness > 0 ? spec_.end_stop_stiffness
                                         : 100.0 * std::abs(hydrostatic_stiffness);
  if (spec_.kind != PtoKind::Rotary && !linearised_) {
    // r(θ) costs two rotations (sin, cos) and a square root in every right-hand side: tabulated
    // like the still-water moment (rom/pitch_model.cpp); r is smooth, so the cubic's error at
    // 5e-4 rad is far below the tolerances (tests/rom/test_runge_kutta.cpp, PitchTables)
    const double span = kPitchTableSpan, dtheta = 5e-4;
    const auto n = static_cast<std::size_t>(2 * span / dtheta) + 1;
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i)
      v[i] = geometry_.pto_lever(theta_eq_ - span + dtheta * static_cast<double>(i));
    lever_table_ = UniformTable(theta_eq_ - span, dtheta, std::move(v));
  }
}

double Pto::lever(double theta) const {
  if (spec_.kind == PtoKind::Rotary || linearised_) return lever_eq_;
  return lever_table_.contains(theta) ? lever_table_(theta) : geometry_.pto_lever(theta);
}

double Pto::stroke(double theta) const {
  if (spec_.kind == PtoKind::Rotary) return theta - theta_eq_;
  if (linearised_) return lever_eq_ * (theta - theta_eq_);
  return geometry_.pto_length(theta) - geometry_.pto_length(theta_eq_);
}

double Pto::force(double theta, double theta_dot, double C) const {
  const double r = lever(theta);
  return C * r * theta_dot + spec_.stiffness * (theta - theta_eq_) / r;
}

double Pto::end_stop_moment(double theta, double theta_dot) const {
  if (!spec_.end_stops) return 0.0;
  return pto::end_stop_moment({*spec_.end_stops, stop_k_, spec_.end_stop_damping}, theta,
                              theta_dot);
}

}  // namespace wec::rom
