#include "sph/probes/global_probes.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

namespace wec::sph {

void FrontProbe::measure(const Simulation& sim, std::vector<double>& values) const {
  const auto& p = sim.particles();
  const int dim = p.dim;
  double front = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    const double z = p.position[i * dim + dim - 1];
    if (z - z_floor_ <= band_) front = std::max(front, p.position[i * dim]);
  }
  values.push_back(front);
}

std::vector<ProbeChannel> EnergyProbe::channels() const {
  return {{prefix_ + "kinetic_energy", "J"}, {prefix_ + "potential_energy", "J"}};
}

void EnergyProbe::measure(const Simulation& sim, std::vector<double>& values) const {
  const auto& p = sim.particles();
  const auto& g = sim.settings().gravity;
  const int dim = p.dim;
  const auto mass = sim.settings().resolution().masses();
  double kinetic = 0.0, potential = 0.0;
  // sum in id order, so that a re-sort cannot change the last bits
  for (std::size_t i : sim.id_slots().slots_in_id_order()) {
    if (!p.is_fluid(i)) continue;
    const double m = mass[p.level[i]];
    for (int d = 0; d < dim; ++d) {
      const double v = p.velocity[i * dim + d];
      kinetic += 0.5 * m * v * v;
      potential -= m * g[d] * p.position[i * dim + d];
    }
  }
  // with a symmetry plane, of the whole symmetric domain (the mirror half has the same energies)
  const double whole = sim.settings().symmetry_y ? 2.0 : 1.0;
  values.push_back(whole * kinetic);
  values.push_back(whole * potential);
}

std::vector<ProbeChannel> MassProbe::channels() const {
  std::vector<ProbeChannel> ch{{prefix_ + "fluid_mass", "kg"}};
  for (int l = 1; l < levels_; ++l)
    ch.push_back({fmt::format("{}level{}_outside_zones", prefix_, l), "1"});
  return ch;
}

void MassProbe::measure(const Simulation& sim, std::vector<double>& values) const {
  const auto& p = sim.particles();
  const int dim = p.dim;
  const auto mass = sim.settings().resolution().masses();
  // each zone grown by one coarser spacing: the settling of the lattice is not a drift
  std::vector<ResolutionZone> grown = zones_;
  for (auto& z : grown) {
    const double margin = sim.settings().resolution().spacing(z.level - 1);
    for (int d = 0; d < dim; ++d) {
      z.lower[d] -= margin;
      z.upper[d] += margin;
    }
  }
  double total = 0.0;
  std::vector<double> count(levels_, 0.0), outside(levels_, 0.0);
  for (std::size_t i : sim.id_slots().slots_in_id_order()) {  // independent of the cell sort
    if (!p.is_fluid(i)) continue;
    const int l = p.level[i];
    total += mass[l];
    if (l == 0 || l >= levels_) continue;
    count[l] += 1.0;
    const double* x = &p.position[i * dim];
    bool in_zone = false;
    for (const auto& z : grown) in_zone = in_zone || (z.level == l && z.contains(dim, x));
    if (!in_zone) outside[l] += 1.0;
  }
  values.push_back((sim.settings().symmetry_y ? 2.0 : 1.0) * total);
  for (int l = 1; l < levels_; ++l) values.push_back(count[l] > 0.0 ? outside[l] / count[l] : 0.0);
}

std::vector<ProbeChannel> DensityRangeProbe::channels() const {
  return {{prefix_ + "density_min", "kg/m^3"}, {prefix_ + "density_max", "kg/m^3"}};
}

void DensityRangeProbe::measure(const Simulation& sim, std::vector<double>& values) const {
  const auto& p = sim.particles();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    lo = std::min(lo, p.density[i]);
    hi = std::max(hi, p.density[i]);
  }
  values.push_back(lo);
  values.push_back(hi);
}

}  // namespace wec::sph
