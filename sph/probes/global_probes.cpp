#include "sph/probes/global_probes.hpp"

#include <algorithm>
#include <limits>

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
  const double m = sim.settings().mass();
  double kinetic = 0.0, potential = 0.0;
  // sum in id order, so that a re-sort cannot change the last bits
  std::vector<std::size_t> by_id(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) by_id[p.id[i]] = i;
  for (std::size_t i : by_id) {
    if (!p.is_fluid(i)) continue;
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
