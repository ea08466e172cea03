#pragma once
// One rotation θ about a fixed axis (point + direction, θ right-handed about the direction),
// driven by the fluid, gravity and an optional PTO:
//   I_axis θ'' = M_fluid + M_gravity + M_spring − c(θ) θ',   c = C X_c'(θ)² or C_rot.
// I_axis = axis·I_cog·axis + m d², d the distance of the CoG from the axis. The damper term is
// integrated exponentially (stable for any C, so C = 1e9 N·s/m behaves as a fixed body).
#include "sph/bodies/pto.hpp"
#include "sph/bodies/rigid_motion.hpp"

namespace wec::sph {

struct HingeSpec {
  MassProperties mass;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();
  double theta0 = 0.0;  // initial angle from the reference (as-built) pose, rad
  double omega0 = 0.0;  // rad/s
  // Angle of the pose the body's particles were generated in (the solver's reference
  // configuration): usually theta0, so a body released from theta0 starts without a jump.
  double particle_angle = 0.0;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  PtoSpec pto;
};

class HingeMotion final : public RigidMotion {
 public:
  explicit HingeMotion(const HingeSpec& spec);
  void predict(double t, double dt, const Load& fluid) override;
  void correct(double t, double dt, const Load& fluid) override;
  Kinematics kinematics() const override;
  // theta, theta_rate, theta_accel, moment_fluid, moment_gravity, moment_pto; with a PTO also
  // pto_length (X_c, linear only), pto_velocity (v_r), pto_force, pto_power, pto_energy.
  std::vector<MotionChannel> channels() const override;
  std::vector<double> values() const override;
  std::vector<double> state() const override;
  void restore(const std::vector<double>& s) override;

  double theta() const { return theta_; }
  double omega() const { return omega_; }
  double inertia_about_axis() const { return inertia_; }
  double gravity_moment(double theta) const;  // about the axis
  double pto_energy() const { return pto_energy_; }
  const Pto& pto() const { return pto_; }

 private:
  double axis_moment(const Load& fluid) const;
  HingeSpec spec_;
  Eigen::Vector3d axis_;
  double inertia_;
  Pto pto_;
  // the completed step (n) and the stage last reached (n+1/2 or n+1)
  double theta_, omega_, stage_theta_, stage_omega_;
  double accel_ = 0.0, m_fluid_ = 0.0, m_gravity_ = 0.0, m_pto_ = 0.0, pto_energy_ = 0.0;
};

}  // namespace wec::sph
