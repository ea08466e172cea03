#pragma once
// Variable resolution: particles of different spacing in one simulation (`[[resolution.zones]]`,
// docs/SCENES.md).
//
// The method is the variable-particle-mass SPH of Omidvar, Stansby & Rogers (2012, "Wave body
// interaction in 2D using SPH with variable particle mass", IJNMF 68; 2013, the same for 3D
// floating bodies, IJNMF 72): the lattice the scene is filled on is refined inside nested boxes,
// each level halving the spacing, and every particle keeps for the whole run the spacing, mass and
// smoothing length of the level it was made at. Pairs use the mean smoothing length
// h_ij = (h_i + h_j)/2 and each particle's own mass (sph/core/pair_block_impl.hpp), which keeps
// the pair forces equal and opposite (momentum conserved to round-off) and the total mass exactly
// constant: no particle is ever created, split, merged or deleted.
//
// Why this and not the alternatives the literature offers:
// - Adaptive particle refinement (Chiron et al. 2018) and splitting/merging (Vacondio et al.
//   2013, 2016) let the fine region stay where the scene put it while the fluid flows through,
//   at the price of daughter/mother bookkeeping, interpolated buffer layers and a mass error at
//   every merge. Coupled sub-domains with interpolated buffers (the variable resolution of
//   DualSPHysics 5.4) do the same with two solvers and one global time step.
// - What we refine is the water around a floating body in waves, where a fluid particle orbits
//   a few wave heights about its place: a Lagrangian fine zone stays around the body for the
//   free decays, forced runs and regular waves the calibration needs, and needs none of that
//   machinery. Its limit is a flow that carries water far (a dam break, a current): there the
//   fine particles go with the water, and the zone with them (docs/SCENES.md says so).
// A particle that leaves its zone stays fine; the `mass` probe reports the fluid's mass and, per
// level, the share of its particles that are outside their zones, so a run shows the drift.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace wec::sph {

// Levels a scene may have: 0.2 -> 0.1 -> 0.05 -> 0.025 m is four.
inline constexpr int kMaxResolutionLevels = 4;

// Level L of a scene whose base spacing is dp: spacing dp / 2^L, smoothing length h / 2^L,
// mass rho0 (dp / 2^L)^dim.
struct Resolution {
  int dim = 2;
  double dp = 0.0, h = 0.0, rho0 = 0.0;
  int levels = 1;  // 1: every particle at the base spacing (the uniform pair loop)

  double scale(int level) const { return std::ldexp(1.0, -level); }
  double spacing(int level) const { return dp * scale(level); }
  double smoothing_length(int level) const { return h * scale(level); }
  double mass(int level) const { return rho0 * std::pow(spacing(level), dim); }
  double finest_smoothing_length() const { return smoothing_length(levels - 1); }
  // mass(L) for every level, for loops over particles (no pow per particle)
  std::array<double, kMaxResolutionLevels> masses() const {
    std::array<double, kMaxResolutionLevels> m{};
    for (int l = 0; l < levels && l < kMaxResolutionLevels; ++l) m[l] = mass(l);
    return m;
  }
  bool variable() const { return levels > 1; }
};

// A box refined to `level` (>= 1); a zone of level L > 1 lies inside one of level L - 1.
struct ResolutionZone {
  std::array<double, 3> lower{}, upper{};  // first dim components used
  int level = 1;
  bool contains(int dim, const double* x) const {
    for (int d = 0; d < dim; ++d)
      if (!(x[d] >= lower[d] && x[d] < upper[d])) return false;
    return true;
  }
};

// The level of a lattice cell of spacing dp / 2^level centred at x: refined while a zone of the
// next level contains its centre.
inline int refined_level(const std::vector<ResolutionZone>& zones, int dim, const double* x,
                         int level) {
  for (const auto& z : zones)
    if (z.level == level + 1 && z.contains(dim, x)) return level + 1;
  return level;
}

// The smoothing length of a particle of level L >= 1 at x: its level's h_L deep in its zone,
// rising linearly to the coarser level's h_{L-1} over the last `width` before the zone's edge. A
// jump of h at the interface breaks the kernel sums there (sum_j V_j grad W_ij is far from zero
// with h_ij = (h_i + h_j)/2 when h_i and h_j differ by 2): still water across it moved at 4.6% of
// sqrt(g H) (tests/sph/cases/test_variable_resolution.cpp), against 0.04% uniform. Faces on or
// beyond the tank's walls are not edges (no coarser fluid lies beyond them).
inline double graded_smoothing_length(const std::vector<ResolutionZone>& zones,
                                      const Resolution& res, int level, const double* x,
                                      const std::array<double, 3>& tank_lower,
                                      const std::array<double, 3>& tank_upper, double width) {
  const double fine = res.smoothing_length(level);
  if (level == 0 || !(width > 0.0)) return fine;
  double depth = 0.0;  // how far inside its level's zones x lies
  for (const auto& z : zones) {
    if (z.level != level || !z.contains(res.dim, x)) continue;
    double d_min = width;
    for (int d = 0; d < res.dim; ++d) {
      const double tol = 1e-9 * res.dp;
      if (z.lower[d] > tank_lower[d] + tol) d_min = std::min(d_min, x[d] - z.lower[d]);
      if (z.upper[d] < tank_upper[d] - tol) d_min = std::min(d_min, z.upper[d] - x[d]);
    }
    depth = std::max(depth, d_min);
  }
  const double coarse = res.smoothing_length(level - 1);
  return std::min(coarse, fine + (coarse - fine) * std::max(0.0, 1.0 - depth / width));
}

}  // namespace wec::sph
