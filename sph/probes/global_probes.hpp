#pragma once
// Probes that reduce over all fluid particles (ordered, serial sums).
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
