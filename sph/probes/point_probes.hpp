#pragma once
// Probes that interpolate the particle field with the kernel at given points.
#include <array>

#include "sph/probes/probe.hpp"

namespace wec::sph {

// Free-surface elevation on the vertical line through (x[, y]) (seed 2.1): the highest z where
// the kernel-interpolated fluid mass sum_j m_j W_ij reaches half of rho0.
class SurfaceElevationProbe final : public Probe {
 public:
  SurfaceElevationProbe(std::string name, std::array<double, 2> horizontal, double z_bottom,
                        double z_top);
  std::vector<ProbeChannel> channels() const override { return {{name_, "m"}}; }
  void measure(const Simulation& sim, std::vector<double>& values) const override;

 private:
  std::string name_;
  std::array<double, 2> xy_;  // x (and y in 3D)
  double z_bottom_, z_top_;
};

// Pressure at a point, two Shepard-normalised kernel interpolations p = sum p_j V_j W_ij /
// sum V_j W_ij (V_j = m / rho_j), one row each:
//   NAME        over fluid and boundary particles (near a DBC wall the boundary particles' own
//               pressure, high at an impact, weighs as much as the fluid's);
//   NAME.fluid  over fluid particles only, the average experiments are usually compared with (at
//               a wall point only the fluid side of the kernel contributes). 0 when no fluid
//               particle is within 2h.
class PressureProbe final : public Probe {
 public:
  PressureProbe(std::string name, std::array<double, 3> position);
  std::vector<ProbeChannel> channels() const override {
    return {{name_, "Pa"}, {name_ + ".fluid", "Pa"}};
  }
  void measure(const Simulation& sim, std::vector<double>& values) const override;

 private:
  std::string name_;
  std::array<double, 3> x_;  // first dim components
};

}  // namespace wec::sph
