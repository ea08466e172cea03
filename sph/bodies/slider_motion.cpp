#include "sph/bodies/slider_motion.hpp"

namespace wec::sph {

SliderMotion::SliderMotion(const SliderSpec& spec)
    : spec_(spec),
      dir_(unit_or_throw(spec.direction, "slider direction")),
      s_(spec.s0),
      v_(spec.v0),
      stage_s_(spec.s0),
      stage_v_(spec.v0) {
  if (!(spec.mass.mass > 0.0)) throw MotionError("slider: mass must be positive");
}

double SliderMotion::accel(const Load& fluid) const {
  return dir_.dot(fluid.force + spec_.mass.mass * spec_.gravity) / spec_.mass.mass;
}

void SliderMotion::predict(double /*t*/, double dt, const Load& fluid) {
  stage_s_ = s_ + 0.5 * dt * v_;
  stage_v_ = v_ + 0.5 * dt * accel(fluid);
}

void SliderMotion::correct(double /*t*/, double dt, const Load& fluid) {
  fluid_ = dir_.dot(fluid.force);
  accel_ = accel(fluid);
  const double v1 = v_ + dt * accel_;
  s_ = stage_s_ = s_ + 0.5 * dt * (v_ + v1);
  v_ = stage_v_ = v1;
}

Kinematics SliderMotion::kinematics() const {
  Kinematics k;
  k.cog0 = spec_.mass.cog;
  k.cog = spec_.mass.cog + stage_s_ * dir_;
  k.velocity = stage_v_ * dir_;
  return k;
}

std::vector<MotionChannel> SliderMotion::channels() const {
  return {{"position", "m"}, {"velocity", "m/s"}, {"accel", "m/s2"}, {"force_fluid", "N"}};
}

std::vector<double> SliderMotion::values() const {
  return {s_, v_, accel_, fluid_};
}

std::vector<double> SliderMotion::state() const {
  return {s_, v_, accel_, fluid_};
}

void SliderMotion::restore(const std::vector<double>& s) {
  check_state_size(s, 4, "slider");
  s_ = stage_s_ = s[0];
  v_ = stage_v_ = s[1];
  accel_ = s[2];
  fluid_ = s[3];
}

}  // namespace wec::sph
