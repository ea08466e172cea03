#include "sph/bodies/hinge_motion.hpp"

#include <cmath>

namespace wec::sph {

namespace {
double inertia_about(const MassProperties& m, const Eigen::Vector3d& point,
                     const Eigen::Vector3d& axis) {
  const double d = axis.cross(m.cog - point).norm();
  return axis.dot(m.inertia * axis) + m.mass * d * d;
}
}  // namespace

HingeMotion::HingeMotion(const HingeSpec& spec)
    : spec_(spec),
      axis_(unit_or_throw(spec.axis, "hinge axis")),
      inertia_(inertia_about(spec.mass, spec.point, axis_)),
      pto_(spec.pto, spec.point, axis_),
      theta_(spec.theta0),
      omega_(spec.omega0),
      stage_theta_(spec.theta0),
      stage_omega_(spec.omega0) {
  if (!(spec.mass.mass > 0.0)) throw MotionError("hinge: mass must be positive");
  if (!(inertia_ > 0.0)) throw MotionError("hinge: inertia about the axis must be positive");
  m_gravity_ = gravity_moment(theta_);
}

double HingeMotion::gravity_moment(double theta) const {
  const Eigen::Vector3d arm = axis_rotation(axis_, theta) * (spec_.mass.cog - spec_.point);
  return axis_.dot(arm.cross(spec_.mass.mass * spec_.gravity));
}

double HingeMotion::axis_moment(const Load& fluid) const {
  return axis_.dot(fluid.moment_about(spec_.point));
}

void HingeMotion::predict(double /*t*/, double dt, const Load& fluid) {
  const double tau = 0.5 * dt;
  const double m_e = axis_moment(fluid) + gravity_moment(theta_) + pto_.spring_moment(theta_) +
                     pto_.end_stop_moment(theta_, omega_);
  stage_theta_ = theta_ + tau * omega_;
  stage_omega_ =
      damped_rate_update(omega_, tau, m_e / inertia_, pto_.rotational_damping(theta_) / inertia_);
}

void HingeMotion::correct(double /*t*/, double dt, const Load& fluid) {
  // loads of the mid stage; the damper exponentially over the whole step
  m_fluid_ = axis_moment(fluid);
  m_gravity_ = gravity_moment(stage_theta_);
  const double m_e = m_fluid_ + m_gravity_ + pto_.spring_moment(stage_theta_) +
                     pto_.end_stop_moment(stage_theta_, stage_omega_);
  const double c = pto_.rotational_damping(stage_theta_);
  double w1 = damped_rate_update(omega_, dt, m_e / inertia_, c / inertia_);
  // the damper moment this update actually applied, and its work over the step
  m_pto_ = inertia_ * (w1 - omega_) / dt - m_e;
  double th1 = theta_ + 0.5 * dt * (omega_ + w1);
  pto_energy_ -= m_pto_ * (th1 - theta_);
  accel_ = (w1 - omega_) / dt;
  theta_ = stage_theta_ = th1;
  omega_ = stage_omega_ = w1;
}

Kinematics HingeMotion::kinematics() const {
  Kinematics k;
  const Eigen::Vector3d arm = spec_.mass.cog - spec_.point;
  k.cog0 = axis_rotation(axis_, spec_.particle_angle) * arm + spec_.point;
  k.rotation = axis_rotation(axis_, stage_theta_ - spec_.particle_angle);
  k.cog = axis_rotation(axis_, stage_theta_) * arm + spec_.point;
  k.omega = stage_omega_ * axis_;
  k.velocity = k.omega.cross(k.cog - spec_.point);
  return k;
}

std::vector<MotionChannel> HingeMotion::channels() const {
  std::vector<MotionChannel> c{{"theta", "rad"},          {"theta_rate", "rad/s"},
                               {"theta_accel", "rad/s2"}, {"moment_fluid", "N.m"},
                               {"moment_gravity", "N.m"}, {"moment_pto", "N.m"}};
  if (pto_.spec().kind == PtoSpec::Kind::None) return c;
  if (pto_.linear()) {
    c.push_back({"pto_length", "m"});
    c.push_back({"pto_velocity", "m/s"});
    c.push_back({"pto_force", "N"});
  } else {
    c.push_back({"pto_velocity", "rad/s"});
    c.push_back({"pto_force", "N.m"});
  }
  c.push_back({"pto_power", "W"});
  c.push_back({"pto_energy", "J"});
  return c;
}

std::vector<double> HingeMotion::values() const {
  std::vector<double> v{theta_, omega_, accel_, m_fluid_, m_gravity_, m_pto_};
  if (pto_.spec().kind == PtoSpec::Kind::None) return v;
  if (pto_.linear()) v.push_back(pto_.length(theta_));
  v.push_back(pto_.relative_velocity(theta_, omega_));
  v.push_back(pto_.force(theta_, omega_));
  v.push_back(pto_.power(theta_, omega_));
  v.push_back(pto_energy_);
  return v;
}

std::vector<double> HingeMotion::state() const {
  return {theta_, omega_, accel_, m_fluid_, m_gravity_, m_pto_, pto_energy_};
}

void HingeMotion::restore(const std::vector<double>& s) {
  check_state_size(s, 7, "hinge");
  theta_ = stage_theta_ = s[0];
  omega_ = stage_omega_ = s[1];
  accel_ = s[2];
  m_fluid_ = s[3];
  m_gravity_ = s[4];
  m_pto_ = s[5];
  pto_energy_ = s[6];
}

}  // namespace wec::sph
