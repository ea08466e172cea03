#include "rom/pto.hpp"

#include <cmath>

#include "common/pto/end_stop.hpp"

namespace wec::rom {

Pto::Pto(const PtoSpec& spec, const geometry::DeviceGeometry& geometry, double theta_eq,
         bool linearised, double hydrostatic_stiffness)
    : spec_(spec), geometry_(geometry), theta_eq_(theta_eq), linearised_(linearised) {
  lever_eq_ = spec_.kind == PtoKind::Rotary ? 1.0 : geometry_.pto_lever(theta_eq_);
  // automatic end-stop stiffness: 100 times the hydrostatic one, stiff but still resolvable
  stop_k_ = spec_.end_stop_stiffness > 0 ? spec_.end_stop_stiffness
                                         : 100.0 * std::abs(hydrostatic_stiffness);
}

double Pto::lever(double theta) const {
  if (spec_.kind == PtoKind::Rotary || linearised_) return lever_eq_;
  return geometry_.pto_lever(theta);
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
