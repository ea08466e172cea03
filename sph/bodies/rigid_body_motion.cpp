#include "sph/bodies/rigid_body_motion.hpp"

namespace wec::sph {

RigidBodyMotion::RigidBodyMotion(std::string kind, std::unique_ptr<RigidMotion> motion)
    : kind_(std::move(kind)), motion_(std::move(motion)), reference_(motion_->kinematics().cog0) {}

RigidPose RigidBodyMotion::advance(Stage stage, double t_n, double dt, const BodyLoad& load) {
  // the solver's moment is about the CoG where it was when the load was summed
  const Load l{load.force, load.moment, motion_->kinematics().cog};
  if (stage == Stage::predictor) {
    motion_->predict(t_n, dt, l);
  } else {
    motion_->correct(t_n, dt, l);
    last_load_ = load;
  }
  return pose();
}

RigidPose RigidBodyMotion::pose() const {
  const Kinematics k = motion_->kinematics();
  RigidPose p;
  p.translation = k.cog - k.cog0;
  p.rotation = k.rotation;
  p.velocity = k.velocity;
  p.angular_velocity = k.omega;
  return p;
}

std::vector<BodyChannel> RigidBodyMotion::channels() const {
  std::vector<BodyChannel> out;
  for (const auto& c : motion_->channels()) out.push_back({c.name, c.units});
  for (const char* n : {"force_fluid_x", "force_fluid_y", "force_fluid_z"}) out.push_back({n, "N"});
  for (const char* n : {"moment_fluid_x", "moment_fluid_y", "moment_fluid_z"})
    out.push_back({n, "N.m"});
  return out;
}

std::vector<double> RigidBodyMotion::channel_values() const {
  std::vector<double> v = motion_->values();
  for (int d = 0; d < 3; ++d) v.push_back(last_load_.force[d]);
  for (int d = 0; d < 3; ++d) v.push_back(last_load_.moment[d]);
  return v;
}

std::vector<double> RigidBodyMotion::state() const {
  std::vector<double> s = motion_->state();
  for (int d = 0; d < 3; ++d) s.push_back(last_load_.force[d]);
  for (int d = 0; d < 3; ++d) s.push_back(last_load_.moment[d]);
  return s;
}

void RigidBodyMotion::restore(std::span<const double> state) {
  if (state.size() < 6) throw MotionError("body " + kind_ + ": checkpoint state too short");
  const std::size_t n = state.size() - 6;
  motion_->restore(std::vector<double>(state.begin(), state.begin() + static_cast<long>(n)));
  for (int d = 0; d < 3; ++d) {
    last_load_.force[d] = state[n + static_cast<std::size_t>(d)];
    last_load_.moment[d] = state[n + 3 + static_cast<std::size_t>(d)];
  }
}

}  // namespace wec::sph
