#pragma once
// Particle shifting (`[effects.shifting]`, docs/SCENES.md): after each step every fluid particle
// is moved a little down the gradient of the particle concentration, towards a more uniform
// arrangement, without changing its velocity, density or mass.
//
// Why: at a resolution zone's interface (sph/core/resolution.hpp) the kernel sums are not those
// of a uniform lattice, and the pressure term's zeroth-order error, about (2 p_i/rho_i) grad C_i
// with grad C_i = sum_j V_j grad_i W_ij, pushes the particles there: still water across a zone
// moved at 1.2% of sqrt(g H) after 10 s against 0.12% uniform. grad C_i is that error's own
// direction, and shifting removes it by moving the particles (a first-order, overdamped
// relaxation) where the pressure term can only accelerate them (an undamped one). This is the
// cure the variable-resolution literature uses: the adaptive particle refinement of Chiron et
// al. (2018, JCP 354) and the splitting and merging of Vacondio et al. (2013, 2016) both run
// delta+-SPH's shifting (Sun et al. 2017, CMAME 315) across their interfaces. The corrected
// pressure gradients that remove the same error (the (p_j - p_i) form, a kernel-gradient
// renormalisation) were not chosen: they give up the equal and opposite pair forces (momentum
// conservation), and the (p_j - p_i) form also the repulsion that keeps particles from
// clumping, which is why the codes that use it shift as well. Measured (docs/VALIDATION.md): on
// still water across a zone it lowers the noise and stops the mixing for the first seconds
// only; over 10 s the largest speed is as without it (the first-order error of the pressure
// gradient where h is graded drives eddies that moving positions does not stop).
//
// The models, by the paper that defines them, with grad C_i over every neighbour (walls and a
// symmetry plane's images included, so particles are not shifted into them), each pair with
// its own h_ij = (h_i + h_j)/2 and V_j = m_j/rho_j:
// - sun2017 (Sun et al. 2017, delta+-SPH): dr_i = -CFL Ma (2 h_i)^2 sum_j [1 + R (W_ij/W(dx))^n]
//   V_j grad_i W_ij, R = 0.2, n = 4 (the term in brackets keeps pairs apart, Monaghan 2000), with
//   Ma = U/c0 for a reference speed U and CFL Ma written as U dt/h_i (the same for their
//   dt = CFL h/c0; with the step's dt the shift per second does not depend on what limits dt):
//   dr_i = -A U dt h_i sum_j [...] V_j grad_i W_ij, A = 4.
// - skillen2013 (Skillen et al. 2013, CMAME 265; DualSPHysics's shifting):
//   dr_i = -A h_i |v_i| dt grad C_i, A = 2: the particle's own speed in place of U, so still
//   water that is at rest is not shifted.
// A free-surface particle (div r = -sum_j V_j r_ij . grad_i W_ij below a threshold, Lind et al.
// 2012, JCP 231; DualSPHysics takes 1.5 in 2D, 2.75 in 3D, against dim inside the fluid) keeps only
// the part of its shift along the surface: the part along its grad C (at the surface dominated by
// the missing neighbours, so the surface normal) is removed.
//
// Stateless: the shift is computed from the positions, densities and velocities of the step, so a
// checkpoint needs nothing more. Per-particle sums over the half neighbour list are accumulated
// in fixed blocks and added up in block order (as the pair loop), so the shift does not depend on
// the thread count.
#include <cstddef>
#include <string>
#include <vector>

#include "sph/core/neighbour_list.hpp"
#include "sph/core/pair_loop.hpp"

namespace wec::sph {

enum class ShiftingModel { none, sun2017, skillen2013 };
std::string to_string(ShiftingModel m);

struct ShiftingSettings {
  ShiftingModel model = ShiftingModel::none;
  double coefficient = 0.0;  // A
  double speed = 0.0;        // sun2017: the reference speed U (m/s)
  // div r below which a particle is at the free surface (its whole support full: dim)
  double surface_divergence = 0.0;
  bool enabled() const { return model != ShiftingModel::none; }
};

// Buffers kept between calls (so a step does not allocate).
struct ShiftingScratch {
  PairScratch blocks;         // the pair loop's block buffers (sph/core/pair_blocks.hpp)
  std::vector<double> total;  // per particle: its sums over every block
};

// The shift of every particle (n*Dim into `shift`; zero for boundary particles) for a step of
// dt, from the fields of `in` (positions, velocities, densities, kinds; with variable resolution
// the masses and smoothing lengths) and, with a symmetry plane, the images of `halo`.
// dx_over_h: the lattice spacing over the smoothing length (sun2017's W(dx)).
template <int Dim>
void shifting_displacement(const NeighbourList& list, const PairInput& in, const PairHalo* halo,
                           const ShiftingSettings& settings, double dt, double dx_over_h,
                           ShiftingScratch& scratch, double* shift);

}  // namespace wec::sph
