#pragma once
// Passive wave absorption (the DualSPHysics damping zone, Altomare et al. 2017): in a zone that
// starts at `start` and runs `length` along `direction`, fluid velocities are multiplied each
// step by exp(−β s² Δt) with s = clamp(d·(x − start)/length, 0, 1): a quadratic ramp from no
// damping at the zone start to the rate β (1/s) at its end and beyond. The exponential form
// equals DualSPHysics's (1 − β s² Δt) to first order and cannot reverse a velocity.
// Usually about one wavelength long at the far end of the tank.
#include <cstddef>
#include <span>

#include <Eigen/Dense>

namespace wec::sph {

struct DampingZoneSpec {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  double length = 1.0;     // m
  double max_rate = 10.0;  // β, 1/s (DualSPHysics's default redumax)
};

class DampingZone {
 public:
  explicit DampingZone(const DampingZoneSpec& spec);
  // The zone that ends at x = x_end (tank end), `length` long, damping along +x.
  static DampingZone far_end(double x_end, double length, double max_rate = 10.0);
  const DampingZoneSpec& spec() const { return spec_; }
  // Ramp coordinate s in [0, 1] and the velocity factor for one step of dt.
  double ramp(const Eigen::Vector3d& x) const;
  double factor(const Eigen::Vector3d& x, double dt) const;
  // Damp the velocities of the particles whose kind is 0 (fluid). Positions and velocities are
  // interleaved n×dim ((x, z) in 2D, (x, y, z) in 3D), as in the particle arrays.
  void apply(int dim, std::span<const double> position, std::span<double> velocity,
             std::span<const int> kind, double dt) const;

 private:
  DampingZoneSpec spec_;
  Eigen::Vector3d dir_;
};

}  // namespace wec::sph
