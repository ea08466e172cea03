#pragma once
// The coupling of rigid bodies with the fluid (docs/DESIGN.md "SPH: solid bodies"): at every
// half-step the fluid load on each body (the sum of m a over its particles of kind `body`, in slot
// order, so independent of the thread count), the body's motion advanced with it, and its particles
// placed rigidly at the pose the motion returns (from their reference positions, so they never
// drift). With a symmetry plane the load is that of the whole symmetric body.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "sph/bodies/body_motion.hpp"
#include "sph/core/particles.hpp"

namespace wec::sph {

// A body: its particles (a contiguous id range, created together) and its motion.
struct Body {
  std::string name;
  std::int64_t first_id = 0;
  std::size_t count = 0;
  std::unique_ptr<BodyMotion> motion;
};

// The load on a body symmetric about the plane y = y0 from the load on its half y > y0 (moment
// about `about`): the mirror half adds the same x and z force and cancels the y force; about a
// point on the plane it adds the same y moment and cancels the x and z moments.
BodyLoad whole_body_load(const BodyLoad& half, const Eigen::Vector3d& about, double y0);

class BodyCoupling {
 public:
  BodyCoupling() = default;
  // `p` in creation order (id = index), each body's particles in its id range; starts the motions.
  // particle_mass[b]: the mass of each of body b's particles (a body has one resolution level).
  BodyCoupling(std::vector<Body> bodies, const Particles& p, std::vector<double> particle_mass,
               std::optional<double> symmetry_y);

  // Whether any body moves or needs its load (else advance() does nothing).
  bool active() const { return active_; }
  // After every re-sort of `p`: the slots whose acceleration makes a body's load.
  void index(const Particles& p);
  // One half-step: loads from `acceleration` (fluid only, no gravity, dim per slot) at time t,
  // motions advanced over dt, moving bodies' particles placed.
  template <int Dim>
  void advance(Stage stage, double t, double dt, const double* acceleration, Particles& p);

  const std::vector<Body>& bodies() const { return bodies_; }
  const BodyLoad& load(std::size_t b) const { return loads_[b]; }
  // Rotation of body b's current pose (identity for a body that does not move).
  const Eigen::Matrix3d& rotation(std::size_t b) const { return rotation_[b]; }
  // Each motion's checkpoint state (BodyMotion::state()) and its restore, by body name.
  std::vector<std::pair<std::string, std::vector<double>>> states() const;
  void restore(const std::function<std::vector<double>(const std::string& body)>& state_of);

 private:
  std::vector<Body> bodies_;
  std::vector<BodyLoad> loads_;
  std::vector<Eigen::Matrix3d> rotation_;
  std::vector<double> reference_position_;  // by id, dim per particle: body particles at t = 0
  std::vector<std::uint32_t> load_particles_;
  std::vector<double> particle_mass_;  // per body
  std::optional<double> symmetry_y_;
  bool active_ = false;
};

}  // namespace wec::sph
