#include "sph/bodies/pto.hpp"

#include <cmath>

#include "sph/bodies/rigid_motion.hpp"

namespace wec::sph {

Pto::Pto(const PtoSpec& spec, const Eigen::Vector3d& hinge, const Eigen::Vector3d& axis)
    : spec_(spec), hinge_(hinge), axis_(axis) {
  if (!(spec.damping >= 0.0) || !std::isfinite(spec.damping))
    throw MotionError("pto: damping C must be finite and not negative");
  if (!(spec.stiffness >= 0.0) || !std::isfinite(spec.stiffness))
    throw MotionError("pto: stiffness must be finite and not negative");
  if (spec.end_stops) {
    const pto::EndStops& e = *spec.end_stops;
    if (!(e.theta[0] < e.theta[1])) throw MotionError("pto: end stops need theta_min < theta_max");
    if (!(e.stiffness > 0.0) || !std::isfinite(e.stiffness))
      throw MotionError("pto: end-stop stiffness must be finite and positive");
    if (!(e.damping >= 0.0) || !std::isfinite(e.damping))
      throw MotionError("pto: end-stop damping must be finite and not negative");
  }
  if (linear() && (spec.arm_point - spec.support).norm() <= 0.0)
    throw MotionError("pto: the cylinder's support and arm points coincide");
}

Eigen::Vector3d Pto::arm_point(double theta) const {
  return axis_rotation(axis_, theta) * (spec_.arm_point - hinge_) + hinge_;
}

double Pto::length(double theta) const {
  return linear() ? (arm_point(theta) - spec_.support).norm() : 0.0;
}

double Pto::lever(double theta) const {
  if (!linear()) return 0.0;
  const Eigen::Vector3d a = arm_point(theta), r = a - spec_.support;
  // d(arm point)/dθ = axis × (a − hinge); dX_c/dθ = that · r / |r|
  return axis_.cross(a - hinge_).dot(r) / r.norm();
}

double Pto::rotational_damping(double theta) const {
  switch (spec_.kind) {
    case PtoSpec::Kind::Linear: {
      const double l = lever(theta);
      return spec_.damping * l * l;
    }
    case PtoSpec::Kind::Rotary:
      return spec_.damping;
    case PtoSpec::Kind::None:
      break;
  }
  return 0.0;
}

double Pto::relative_velocity(double theta, double omega) const {
  return linear() ? lever(theta) * omega : omega;
}

double Pto::force(double theta, double omega) const {
  return spec_.kind == PtoSpec::Kind::None ? 0.0 : -spec_.damping * relative_velocity(theta, omega);
}

double Pto::power(double theta, double omega) const {
  const double v = relative_velocity(theta, omega);
  return spec_.kind == PtoSpec::Kind::None ? 0.0 : spec_.damping * v * v;
}

double Pto::spring_moment(double theta) const {
  return -spec_.stiffness * (theta - spec_.stiffness_angle);
}

double Pto::end_stop_moment(double theta, double omega) const {
  return spec_.end_stops ? pto::end_stop_moment(*spec_.end_stops, theta, omega) : 0.0;
}

double time_integral(const std::vector<double>& time, const std::vector<double>& value) {
  if (time.size() != value.size()) throw MotionError("time integral: series lengths differ");
  double sum = 0.0;
  for (std::size_t i = 1; i < time.size(); ++i)
    sum += 0.5 * (value[i] + value[i - 1]) * (time[i] - time[i - 1]);
  return sum;
}

double mean_over_last_periods(const std::vector<double>& time, const std::vector<double>& value,
                              double period, int periods) {
  if (time.size() != value.size() || time.size() < 2)
    throw MotionError("mean power: needs two or more samples of equal-length series");
  if (!(period > 0.0) || periods < 1)
    throw MotionError("mean power: period and number of periods must be positive");
  const double t1 = time.back(), t0 = t1 - period * periods;
  if (t0 < time.front())
    throw MotionError("mean power: the run is shorter than the requested " +
                      std::to_string(periods) + " periods");
  double sum = 0.0;
  for (std::size_t i = 1; i < time.size(); ++i) {
    const double a = time[i - 1], b = time[i];
    if (b <= t0) continue;
    double va = value[i - 1];
    double ta = a;
    if (a < t0) {  // interpolate at the window start
      va = value[i - 1] + (value[i] - value[i - 1]) * (t0 - a) / (b - a);
      ta = t0;
    }
    sum += 0.5 * (va + value[i]) * (b - ta);
  }
  return sum / (t1 - t0);
}

}  // namespace wec::sph
