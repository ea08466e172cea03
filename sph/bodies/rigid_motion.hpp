#pragma once
// Rigid-body dynamics of one SPH body (its boundary particles move rigidly with it), independent
// of the particle solver: the solver hands in the fluid load on the body and reads back the pose.
// Time stepping follows the symplectic predictor-corrector of the fluid (DualSPHysics form):
//   predict: v^{n+1/2} = v^n + dt/2 a^n,       x^{n+1/2} = x^n + dt/2 v^n
//   correct: v^{n+1}   = v^n + dt   a^{n+1/2}, x^{n+1}   = x^n + dt/2 (v^n + v^{n+1})
// where a^n uses the fluid load computed at the particle positions of stage n.
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace wec::sph {

class MotionError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// A force and its moment about `point` (sum over the body's particles of the fluid forces).
struct Load {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_about(const Eigen::Vector3d& p) const {
    return moment + (point - p).cross(force);
  }
};

// Mass, centre of gravity (reference pose) and inertia tensor about the CoG (world axes at the
// reference pose). 2D bodies give values per metre of width and use inertia(1, 1) (about y).
struct MassProperties {
  double mass = 1.0;
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();
};

// Pose and velocity: the body point whose reference position is p0 is at
// rotation (p0 - cog0) + cog and moves with velocity + omega x (p - cog).
struct Kinematics {
  Eigen::Vector3d cog0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_of(const Eigen::Vector3d& p0) const {
    return rotation * (p0 - cog0) + cog;
  }
  Eigen::Vector3d velocity_at(const Eigen::Vector3d& p) const {
    return velocity + omega.cross(p - cog);
  }
};

// One named series a motion reports (θ, X_c, PTO power, ...).
struct MotionChannel {
  std::string name, units;
};

class RigidMotion {
 public:
  virtual ~RigidMotion() = default;
  // Advance from stage n (time t) to n+1/2 with the fluid load at stage n.
  virtual void predict(double t, double dt, const Load& fluid) = 0;
  // Advance from stage n (time t) to n+1 with the fluid load at stage n+1/2.
  virtual void correct(double t, double dt, const Load& fluid) = 0;
  // Pose at the last stage reached (n+1/2 after predict, n+1 after correct).
  virtual Kinematics kinematics() const = 0;
  // Series this motion reports, and their values at the last completed step.
  virtual std::vector<MotionChannel> channels() const = 0;
  virtual std::vector<double> values() const = 0;
  // State at the last completed step, for checkpoints; restore() takes what state() gave.
  virtual std::vector<double> state() const = 0;
  virtual void restore(const std::vector<double>& s) = 0;
};

// Rotation by `angle` (right-handed) about the unit axis.
Eigen::Matrix3d axis_rotation(const Eigen::Vector3d& unit_axis, double angle);
// Unit vector of `v`; throws MotionError naming `what` if v is zero or not finite.
Eigen::Vector3d unit_or_throw(const Eigen::Vector3d& v, const std::string& what);
// ω_new = ω + τ a_e ... for I ω' = M_e − c ω over τ with M_e constant (exact; stable for any
// c >= 0): the damper is integrated exponentially so a huge PTO damping cannot blow up.
double damped_rate_update(double rate, double tau, double explicit_accel, double damping_rate);
// Throws MotionError if `s` does not hold `n` values.
void check_state_size(const std::vector<double>& s, std::size_t n, const std::string& who);

}  // namespace wec::sph
