#include "sph/bodies/prescribed_motion.hpp"

namespace wec::sph {

PrescribedMotion::PrescribedMotion(const PrescribedSpec& spec)
    : spec_(spec), dir_(unit_or_throw(spec.direction, "prescribed motion direction")) {
  if (!spec.law) throw MotionError("prescribed motion: no motion law given");
  if (!(spec.mass.mass >= 0.0)) throw MotionError("prescribed motion: mass must not be negative");
  const double d = dir_.cross(spec.mass.cog - spec.point).norm();
  inertia_ = dir_.dot(spec.mass.inertia * dir_) + spec.mass.mass * d * d;
}

Kinematics PrescribedMotion::at(double t) const {
  Kinematics k;
  k.cog0 = spec_.mass.cog;
  const double s = spec_.law->value(t), ds = spec_.law->rate(t);
  if (spec_.kind == PrescribedSpec::Kind::Translation) {
    k.cog = spec_.mass.cog + s * dir_;
    k.velocity = ds * dir_;
  } else {
    k.rotation = axis_rotation(dir_, s);
    k.cog = k.rotation * (spec_.mass.cog - spec_.point) + spec_.point;
    k.omega = ds * dir_;
    k.velocity = k.omega.cross(k.cog - spec_.point);
  }
  return k;
}

void PrescribedMotion::predict(double t, double dt, const Load& /*fluid*/) {
  time_ = t;
  stage_time_ = t + 0.5 * dt;
}

void PrescribedMotion::correct(double t, double dt, const Load& fluid) {
  const double t_mid = t + 0.5 * dt;
  const Kinematics mid = at(t_mid);
  const double m = spec_.mass.mass;
  s_accel_ = spec_.law->accel(t_mid);
  if (spec_.kind == PrescribedSpec::Kind::Translation) {
    fluid_along_ = dir_.dot(fluid.force);
    hold_vec_ = m * s_accel_ * dir_ - fluid.force - m * spec_.gravity;
    hold_ = dir_.dot(hold_vec_);
  } else {
    fluid_along_ = dir_.dot(fluid.moment_about(spec_.point));
    gravity_axis_ = dir_.dot((mid.cog - spec_.point).cross(m * spec_.gravity));
    hold_ = inertia_ * s_accel_ - fluid_along_ - gravity_axis_;
  }
  time_ = stage_time_ = t + dt;
}

Kinematics PrescribedMotion::kinematics() const {
  return at(stage_time_);
}

std::vector<MotionChannel> PrescribedMotion::channels() const {
  if (spec_.kind == PrescribedSpec::Kind::Translation)
    return {{"position", "m"},        {"velocity", "m/s"},     {"accel", "m/s2"},
            {"force_fluid", "N"},     {"holding_force", "N"},  {"holding_force_x", "N"},
            {"holding_force_y", "N"}, {"holding_force_z", "N"}};
  return {{"theta", "rad"},        {"theta_rate", "rad/s"},   {"theta_accel", "rad/s2"},
          {"moment_fluid", "N.m"}, {"moment_gravity", "N.m"}, {"holding_moment", "N.m"}};
}

std::vector<double> PrescribedMotion::values() const {
  const double s = spec_.law->value(time_), ds = spec_.law->rate(time_);
  if (spec_.kind == PrescribedSpec::Kind::Translation)
    return {s, ds, s_accel_, fluid_along_, hold_, hold_vec_.x(), hold_vec_.y(), hold_vec_.z()};
  return {s, ds, s_accel_, fluid_along_, gravity_axis_, hold_};
}

std::vector<double> PrescribedMotion::state() const {
  return {time_, s_accel_,      fluid_along_,  gravity_axis_,
          hold_, hold_vec_.x(), hold_vec_.y(), hold_vec_.z()};
}

void PrescribedMotion::restore(const std::vector<double>& s) {
  check_state_size(s, 8, "prescribed motion");
  time_ = stage_time_ = s[0];
  s_accel_ = s[1];
  fluid_along_ = s[2];
  gravity_axis_ = s[3];
  hold_ = s[4];
  hold_vec_ = Eigen::Vector3d(s[5], s[6], s[7]);
}

}  // namespace wec::sph
