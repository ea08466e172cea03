#include "sph/probes/point_probes.hpp"

#include <cmath>

#include "sph/core/wendland_c2.hpp"

namespace wec::sph {

namespace {

double kernel_value(int dim, double h, double r) {
  return dim == 2 ? WendlandC2<2>(h).value(r) : WendlandC2<3>(h).value(r);
}

}  // namespace

SurfaceElevationProbe::SurfaceElevationProbe(std::string name, std::array<double, 2> horizontal,
                                             double z_bottom, double z_top)
    : name_(std::move(name)), xy_(horizontal), z_bottom_(z_bottom), z_top_(z_top) {}

void SurfaceElevationProbe::measure(const Simulation& sim, std::vector<double>& values) const {
  const auto& s = sim.settings();
  const auto& p = sim.particles();
  const int dim = s.dim;
  // (variable resolution: each particle with its own mass and h; the base level's are the largest)
  const Resolution res = s.resolution();
  const auto mass = res.masses();
  const double support = 2.0 * s.h;
  // fluid particles near the vertical line: horizontal offset, height and level
  std::vector<double> off2, z;
  std::vector<int> level_of;
  std::vector<double> h_of;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    double d2 = 0.0;
    for (int d = 0; d < dim - 1; ++d) {
      const double dx = p.position[i * dim + d] - xy_[d];
      d2 += dx * dx;
    }
    if (d2 < support * support) {
      off2.push_back(d2);
      z.push_back(p.position[i * dim + dim - 1]);
      level_of.push_back(p.level[i]);
      h_of.push_back(p.smoothing_length[i]);
    }
    // with a symmetry plane, the particle's mirror image counts as well (3D only)
    if (s.symmetry_y) {
      const double dx = p.position[i * dim] - xy_[0];
      const double dy = 2.0 * *s.symmetry_y - p.position[i * dim + 1] - xy_[1];
      const double m2 = dx * dx + dy * dy;
      if (m2 < support * support) {
        off2.push_back(m2);
        z.push_back(p.position[i * dim + dim - 1]);
        level_of.push_back(p.level[i]);
        h_of.push_back(p.smoothing_length[i]);
      }
    }
  }
  // sample the mass sum from the top down; the first sample at or above half rho0 is the surface
  const double half = 0.5 * s.eos.rho0;
  const double dz = 0.1 * res.spacing(res.levels - 1);
  auto mass_at = [&](double zs) {
    double sum = 0.0;
    for (std::size_t k = 0; k < z.size(); ++k)
      sum += mass[level_of[k]] *
             kernel_value(dim, h_of[k], std::sqrt(off2[k] + (z[k] - zs) * (z[k] - zs)));
    return sum;
  };
  double z_max = z_bottom_;
  for (double zk : z) z_max = std::max(z_max, zk);
  double above = std::min(z_top_, z_max + support);
  double m_above = mass_at(above);
  double level = z_bottom_;  // dry line
  for (double zs = above - dz; zs >= z_bottom_; zs -= dz) {
    const double ms = mass_at(zs);
    if (ms >= half) {
      // linear interpolation between the samples around the crossing
      level = zs + dz * (ms - half) / std::max(ms - m_above, 1e-300);
      break;
    }
    above = zs;
    m_above = ms;
  }
  values.push_back(level);
}

PressureProbe::PressureProbe(std::string name, std::array<double, 3> position)
    : name_(std::move(name)), x_(position) {}

void PressureProbe::measure(const Simulation& sim, std::vector<double>& values) const {
  const auto& s = sim.settings();
  const auto& p = sim.particles();
  const int dim = s.dim;
  double num = 0.0, den = 0.0, num_fluid = 0.0, den_fluid = 0.0;
  // each particle, and with a symmetry plane its mirror image as well (3D only)
  const int images = s.symmetry_y ? 2 : 1;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int image = 0; image < images; ++image) {
      double r2 = 0.0;
      for (int d = 0; d < dim; ++d) {
        double x = p.position[i * dim + d];
        if (image == 1 && d == 1) x = 2.0 * *s.symmetry_y - x;
        r2 += (x - x_[d]) * (x - x_[d]);
      }
      const double h = p.smoothing_length[i];
      if (r2 >= 4.0 * h * h) continue;
      const double w = kernel_value(dim, h, std::sqrt(r2)) / p.density[i];
      const double pw = s.eos.pressure(p.density[i]) * w;
      num += pw;
      den += w;
      if (p.is_fluid(i)) {
        num_fluid += pw;
        den_fluid += w;
      }
    }
  }
  values.push_back(den > 0.0 ? num / den : 0.0);
  values.push_back(den_fluid > 0.0 ? num_fluid / den_fluid : 0.0);
}

}  // namespace wec::sph
