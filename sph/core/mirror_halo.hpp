#pragma once
// A symmetry plane y = y0 (3D, `[domain] symmetry = "y"`): the solver simulates the half y > y0
// of a domain that is symmetric about the plane, and every particle within the neighbour radius
// of the plane has a mirror image (position reflected, y velocity reversed, density, pressure
// and kind kept). A particle interacts with the images as with any neighbour, but a pair with an
// image adds to the particle only: the image's own share is its source's pair with the mirror of
// the particle, which the source gets in the same way. So a particle near the plane sees the
// whole symmetric domain around it, the normal velocity at the plane is zero by symmetry and the
// tangential one is free (a free-slip plane, not a wall: a DBC wall at y0 takes 21% of the half
// float's moment away, docs/SCENES.md), and no particle needs to cross it.
//
// The images are the halo of a domain decomposition in miniature: their own slots (sorted by
// their own cell grid), the slot of the source each copies, refreshed before each evaluation;
// the pair loop reads them through a separate list (pair_loop.hpp, PairHalo).
#include <array>
#include <cstdint>
#include <vector>

#include "sph/core/cell_list.hpp"
#include "sph/core/neighbour_list.hpp"
#include "sph/core/pair_loop.hpp"

namespace wec::sph {

class MirrorHalo {
 public:
  MirrorHalo() = default;
  // The plane y = plane_y; images are sorted on a grid of `cell`-wide cells over [lower, upper]
  // (a grid that covers the particles is enough: images below it clamp into its border cells).
  MirrorHalo(double plane_y, const std::array<double, 3>& lower, const std::array<double, 3>& upper,
             double cell);

  // After each neighbour-list build, on the same (sorted) positions: the images of the
  // particles nearer the plane than `radius`, and for each of the n particles the images within
  // `radius` of it (boundary-boundary pairs excluded, as in the neighbour list).
  void build(const double* position, const int* kind, std::size_t n, double radius);

  // Before each evaluation: the images take their sources' current state (`in`: the fields the
  // pair loop reads, in slot order; with variable resolution their masses and smoothing lengths
  // too). The images' PairInput copies the model constants of `in`.
  void refresh(const PairInput& in);

  // The images as the pair loop reads them (valid after refresh()).
  const PairHalo& pair_halo() const { return halo_; }
  std::size_t size() const { return source_.size(); }

 private:
  double y0_ = 0.0;
  CellList<3> cells_;
  std::vector<std::uint32_t> source_;  // per image (in its sorted order), its source's slot
  std::vector<double> position_, velocity_, density_, pressure_, inv_density_, sound_;
  std::vector<double> mass_, smoothing_;  // variable resolution only
  std::vector<int> kind_;
  NeighbourList list_;
  PairHalo halo_;
  std::vector<std::size_t> order_;
  std::vector<double> scratch_;
};

}  // namespace wec::sph
