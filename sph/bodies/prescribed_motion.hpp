#pragma once
// A body held to a prescribed path: a translation s(t) along a direction (piston wave maker) or
// a rotation θ(t) about an axis (forced oscillation). It reports the load that holding it to the
// path needs: what the actuator adds to fluid and gravity to produce the motion,
//   translation: F_hold = m s'' d − F_fluid − m g        (vector; and its component along d)
//   rotation:    M_hold = I_axis θ'' − M_fluid − M_gravity (about the axis)
#include <memory>

#include "sph/bodies/motion_law.hpp"
#include "sph/bodies/rigid_motion.hpp"

namespace wec::sph {

struct PrescribedSpec {
  enum class Kind { Translation, Rotation };
  Kind kind = Kind::Translation;
  MassProperties mass;
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // translation direction or rotation axis
  Eigen::Vector3d point = Eigen::Vector3d::Zero();       // a point on the rotation axis
  std::shared_ptr<const MotionLaw> law;                  // s(t) in m or θ(t) in rad
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
};

class PrescribedMotion final : public RigidMotion {
 public:
  explicit PrescribedMotion(const PrescribedSpec& spec);
  void predict(double t, double dt, const Load& fluid) override;
  void correct(double t, double dt, const Load& fluid) override;
  Kinematics kinematics() const override;
  // translation: position, velocity, accel, force_fluid, holding_force (along d),
  //   holding_force_x/y/z; rotation: theta, theta_rate, theta_accel, moment_fluid,
  //   moment_gravity, holding_moment (about the axis).
  std::vector<MotionChannel> channels() const override;
  std::vector<double> values() const override;
  std::vector<double> state() const override;
  void restore(const std::vector<double>& s) override;

  double inertia_about_axis() const { return inertia_; }

 private:
  Kinematics at(double t) const;
  PrescribedSpec spec_;
  Eigen::Vector3d dir_;
  double inertia_ = 0.0;
  double time_ = 0.0, stage_time_ = 0.0;  // completed step, stage last reached
  // loads of the last completed step (mid-stage fluid load, law at the mid time)
  double s_accel_ = 0.0, fluid_along_ = 0.0, gravity_axis_ = 0.0, hold_ = 0.0;
  Eigen::Vector3d hold_vec_ = Eigen::Vector3d::Zero();
};

}  // namespace wec::sph
