#pragma once
// Probes that reduce over all fluid particles (ordered, serial sums).
#include <vector>

#include "sph/core/resolution.hpp"
#include "sph/probes/probe.hpp"

namespace wec::sph {

// Surge front: the largest x of the fluid particles within `band` above the floor at z_floor.
class FrontProbe final : public Probe {
 public:
  FrontProbe(std::string name, double z_floor, double band)
      : name_(std::move(name)), z_floor_(z_floor), band_(band) {}
  std::vector<ProbeChannel> channels() const override { return {{name_, "m"}}; }
  void measure(const Simulation& sim, std::vector<double>& values) const override;

 private:
  std::string name_;
  double z_floor_, band_;
};

// Total kinetic energy sum m v^2/2 and potential energy sum -m g.x of the fluid.
class EnergyProbe final : public Probe {
 public:
  explicit EnergyProbe(std::string prefix) : prefix_(std::move(prefix)) {}
  std::vector<ProbeChannel> channels() const override;
  void measure(const Simulation& sim, std::vector<double>& values) const override;

 private:
  std::string prefix_;  // "" -> kinetic_energy, potential_energy
};

// The fluid's total mass (of the whole domain with a symmetry plane), and for each level L >= 1
// of variable resolution the share of its fluid particles farther than one level-(L-1) spacing
// outside every zone of level L: how far the Lagrangian zones have drifted
// (sph/core/resolution.hpp).
class MassProbe final : public Probe {
 public:
  MassProbe(std::string prefix, std::vector<ResolutionZone> zones, int levels)
      : prefix_(std::move(prefix)), zones_(std::move(zones)), levels_(levels) {}
  std::vector<ProbeChannel> channels() const override;
  void measure(const Simulation& sim, std::vector<double>& values) const override;

 private:
  std::string prefix_;
  std::vector<ResolutionZone> zones_;
  int levels_;
};

// Minimum and maximum fluid density.
class DensityRangeProbe final : public Probe {
 public:
  explicit DensityRangeProbe(std::string prefix) : prefix_(std::move(prefix)) {}
  std::vector<ProbeChannel> channels() const override;
  void measure(const Simulation& sim, std::vector<double>& values) const override;

 private:
  std::string prefix_;
};

}  // namespace wec::sph
