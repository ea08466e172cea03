#pragma once
// A free rigid body: 6 DOF in 3D (Newton-Euler, Euler's equations in the body frame,
// orientation as a unit quaternion advanced by the exponential map), 3 DOF in 2D (x, z and the
// rotation about y; the y force and the x, z moments are ignored).
//   m x'' = F_fluid + m g,   I_b ω_b' = M_b − ω_b × I_b ω_b   (M about the CoG)
#include "sph/bodies/rigid_motion.hpp"

namespace wec::sph {

struct FreeSpec {
  int dim = 3;
  MassProperties mass;  // inertia about the CoG at the reference pose (world axes)
  Eigen::Vector3d velocity0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega0 = Eigen::Vector3d::Zero();  // world frame, rad/s
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
};

class FreeMotion final : public RigidMotion {
 public:
  explicit FreeMotion(const FreeSpec& spec);
  void predict(double t, double dt, const Load& fluid) override;
  void correct(double t, double dt, const Load& fluid) override;
  Kinematics kinematics() const override;
  // 3D: x, y, z, vx, vy, vz, qw, qx, qy, qz, wx, wy, wz, force_x/y/z (fluid);
  // 2D: x, z, angle (about y), vx, vz, wy, force_x, force_z, moment_y (fluid, about the CoG).
  std::vector<MotionChannel> channels() const override;
  std::vector<double> values() const override;
  std::vector<double> state() const override;
  void restore(const std::vector<double>& s) override;

  Eigen::Vector3d angular_momentum() const;  // about the CoG, world frame
  double kinetic_energy() const;

 private:
  Eigen::Vector3d linear_accel(const Load& fluid) const;
  Eigen::Vector3d angular_accel(const Load& fluid, const Eigen::Vector3d& cog,
                                const Eigen::Quaterniond& q, const Eigen::Vector3d& omega) const;
  FreeSpec spec_;
  Eigen::Matrix3d inertia_body_, inertia_body_inv_;  // about the CoG, reference-pose frame
  Eigen::Vector3d x_, v_, w_, sx_, sv_, sw_;
  Eigen::Quaterniond q_, sq_;
  Eigen::Vector3d force_ = Eigen::Vector3d::Zero(), moment_ = Eigen::Vector3d::Zero();
};

}  // namespace wec::sph
