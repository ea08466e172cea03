#include "sph/bodies/rigid_motion.hpp"

#include <cmath>

namespace wec::sph {

Eigen::Matrix3d axis_rotation(const Eigen::Vector3d& unit_axis, double angle) {
  return Eigen::AngleAxisd(angle, unit_axis).toRotationMatrix();
}

Eigen::Vector3d unit_or_throw(const Eigen::Vector3d& v, const std::string& what) {
  const double n = v.norm();
  if (!(n > 0.0) || !std::isfinite(n)) throw MotionError(what + ": direction must be non-zero");
  return v / n;
}

double damped_rate_update(double rate, double tau, double explicit_accel, double damping_rate) {
  // exact solution of w' = a - λ w over τ: w + τ g(λτ) (a − λ w), g(φ) = (1 − e^{−φ})/φ
  const double phi = damping_rate * tau;
  const double g = phi > 1e-12 ? -std::expm1(-phi) / phi : 1.0;
  return rate + tau * g * (explicit_accel - damping_rate * rate);
}

void check_state_size(const std::vector<double>& s, std::size_t n, const std::string& who) {
  if (s.size() != n)
    throw MotionError(who + ": checkpoint state holds " + std::to_string(s.size()) +
                      " values, expected " + std::to_string(n));
}

}  // namespace wec::sph
