#pragma once
// Adapts a RigidMotion (sph/bodies/rigid_motion.hpp: prescribed, hinge, slider, free) to the
// solver's BodyMotion interface (sph/bodies/body_motion.hpp). The reference point is the body's
// CoG at t = 0; the solver's load moment is about the CoG's current position.
#include <memory>
#include <string>

#include "sph/bodies/body_motion.hpp"
#include "sph/bodies/rigid_motion.hpp"

namespace wec::sph {

class RigidBodyMotion final : public BodyMotion {
 public:
  RigidBodyMotion(std::string kind, std::unique_ptr<RigidMotion> motion);
  std::string kind() const override { return kind_; }
  bool moves() const override { return true; }
  Eigen::Vector3d reference_point() const override { return reference_; }
  RigidPose advance(Stage stage, double t_n, double dt, const BodyLoad& load) override;
  RigidPose pose() const override;
  // The motion's channels, then the fluid load: force_x/y/z and moment_x/y/z about the CoG.
  std::vector<BodyChannel> channels() const override;
  std::vector<double> channel_values() const override;
  std::vector<double> state() const override;
  void restore(std::span<const double> state) override;
  const RigidMotion& motion() const { return *motion_; }

 private:
  std::string kind_;
  std::unique_ptr<RigidMotion> motion_;
  Eigen::Vector3d reference_;
  BodyLoad last_load_;  // of the last corrector (mid-step load)
};

}  // namespace wec::sph
