#pragma once
// How a rigid body of boundary particles moves: one object per body, called once per integrator
// half-step (never per pair). The solver sums the fluid load on the body's particles, hands it to
// the motion, and places the particles at the rigid pose the motion returns.
//
// Contract (symplectic predictor-corrector, see sph/core/simulation.cpp):
//   predictor: advance(Stage::predictor, t_n, dt, load at t_n)       -> pose at t_n + dt/2
//   corrector: advance(Stage::corrector, t_n, dt, load at t_n + dt/2) -> pose at t_n + dt
// Poses are absolute (relative to the body's reference configuration at t = 0), so a motion
// never accumulates particle drift: particle k is placed at
//   x_k = reference_point + translation + rotation * (x0_k - reference_point)
//   v_k = velocity + angular_velocity x (x_k - (reference_point + translation)).
// In 2D the solver uses the (x, z) components of these 3-vectors; y is ignored.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wec::sph {

enum class Stage { predictor, corrector };

// Fluid load on the body: sum over its particles of the force the fluid exerts on them, and
// the moment of those forces about the current position of the body's reference point.
struct BodyLoad {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N (2D: N per metre of width)
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // N m about the reference point
};

// Rigid pose of a body, relative to its reference configuration.
struct RigidPose {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();       // m, of the reference point
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();      // body-fixed -> world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          // m/s, of the reference point
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // rad/s
};

// What the solver tells a motion about its body when the simulation is built.
struct BodyInfo {
  std::string name;
  int dim = 2;
  std::size_t particle_count = 0;
  double particle_mass = 0.0;  // kg (2D: kg per metre) of one boundary particle
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // of the particles at t = 0
};

// One series channel a motion reports (e.g. pitch angle, PTO power).
struct BodyChannel {
  std::string name, units;
};

class BodyMotion {
 public:
  virtual ~BodyMotion() = default;
  // The scene name of this motion ("fixed", "prescribed", "hinge", ...).
  virtual std::string kind() const = 0;
  // false: the particles never move; the solver skips the load sum and the placement.
  virtual bool moves() const = 0;
  // true: the solver sums the fluid load on this body every half-step and passes it to
  // advance() (a fixed float that reports its excitation load needs it without moving).
  virtual bool needs_load() const { return moves(); }
  // Body-fixed point the pose and the load moment refer to (CoG, hinge point), at t = 0.
  virtual Eigen::Vector3d reference_point() const = 0;
  // Called once, before the first step.
  virtual void start(const BodyInfo& /*info*/) {}
  // Advance the body over one half-step of the integrator (see the contract above).
  virtual RigidPose advance(Stage stage, double t_n, double dt, const BodyLoad& load) = 0;
  // Pose at the current time (after a corrector, after start(), after restore()).
  virtual RigidPose pose() const = 0;
  // Series channels and their current values (same order, same length).
  virtual std::vector<BodyChannel> channels() const { return {}; }
  virtual std::vector<double> channel_values() const { return {}; }
  // Everything needed to continue bit-identically after a checkpoint.
  virtual std::vector<double> state() const { return {}; }
  virtual void restore(std::span<const double> /*state*/) {}
};

// A body that never moves (tank walls, a fixed float).
class FixedMotion final : public BodyMotion {
 public:
  std::string kind() const override { return "fixed"; }
  bool moves() const override { return false; }
  Eigen::Vector3d reference_point() const override { return Eigen::Vector3d::Zero(); }
  RigidPose advance(Stage, double, double, const BodyLoad&) override { return {}; }
  RigidPose pose() const override { return {}; }
};

}  // namespace wec::sph
