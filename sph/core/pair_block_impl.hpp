// The pair terms and the per-block loop of the pair loop, included by pair_block.cpp (baseline
// x86-64) and pair_block_avx2.cpp (built with -mavx2), WECSPH_PAIR_ISA naming the namespace each
// builds into. Everything here is in that namespace or an unnamed one, so neither file's inline
// code can stand in for the other's at link time (the test PairLoop.Avx2CodeStaysInItsFile checks
// that the AVX2 object defines nothing outside wec::sph::avx2).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "sph/core/pair_block.hpp"
#include "sph/core/particles.hpp"
#include "sph/core/tait_eos.hpp"
#include "sph/core/wendland_c2.hpp"

#ifndef WECSPH_PAIR_ISA
#error "define WECSPH_PAIR_ISA (the namespace) before including pair_block_impl.hpp"
#endif

namespace wec::sph::WECSPH_PAIR_ISA {
namespace {

constexpr int kFluid = static_cast<int>(ParticleKind::fluid);

// What one pair evaluation knows; r = r_i - r_j, v = v_i - v_j, fac = (dW/dr)/r <= 0.
// Variable: particles of several resolution levels (sph/core/resolution.hpp), each pair with
// its own masses m_i, m_j and smoothing length h = (h_i + h_j)/2; otherwise every particle has
// the scene's one mass and h, and those three fields are not read.
template <int Dim, bool Variable>
struct Pair {
  double r[Dim];
  double v[Dim];
  double r2, fac, vr, inv_r2_eta2;
  double rho_i, rho_j, inv_rho_i, inv_rho_j, c_i, c_j;
  double m_i, m_j, h;
};

// ---- density diffusion policies (fluid-fluid pairs only): the terms for i and for j ----
struct NoDiffusion {
  static constexpr bool enabled = false;
  NoDiffusion(const PairInput&, const PairModel&, double) {}
  bool vector_safe() const { return true; }
  template <bool, int Dim, bool Variable>
  void terms(const Pair<Dim, Variable>&, double&, double&) const {}
};

struct Molteni2009 {
  static constexpr bool enabled = true;
  // (the pair loop drops it for a fluid particle with a wall neighbour, as DualSPHysics does)
  double coeff, mass, coeff_per_h;
  Molteni2009(const PairInput& in, const PairModel& m, double)
      : coeff(2.0 * m.delta * in.h * in.c0), mass(in.mass), coeff_per_h(2.0 * m.delta * in.c0) {}
  bool vector_safe() const { return true; }
  // 2 delta h c0 (rho_j - rho_i) (r_ji . grad_i W)/(r^2 + eta^2) m_j/rho_j, r_ji.grad_i W = -r2 fac
  // (the same for j with i and j swapped: r.grad W and r^2 are symmetric)
  template <bool, int Dim, bool Variable>
  void terms(const Pair<Dim, Variable>& p, double& to_i, double& to_j) const {
    if constexpr (Variable) {
      const double common =
          coeff_per_h * p.h * (-p.r2 * p.fac) * p.inv_r2_eta2 * (p.rho_j - p.rho_i);
      to_i = common * p.m_j * p.inv_rho_j;
      to_j = -common * p.m_i * p.inv_rho_i;
    } else {
      const double common = coeff * (-p.r2 * p.fac) * p.inv_r2_eta2 * mass * (p.rho_j - p.rho_i);
      to_i = common * p.inv_rho_j;
      to_j = -common * p.inv_rho_i;
    }
  }
};

struct Fourtakas2019 {
  static constexpr bool enabled = true;
  double coeff, mass, rho0, coeff_per_h;
  TaitRootMinusOne tait_root_minus_one;
  double k[3];  // -rho0 g / B: hydrostatic (p_j - p_i)/B = k . r_ij
  // |k . r| stays inside the inverse-Tait series' range for every listed pair, so the vector pass
  // needs no branch to the pow fallback (true unless c0 is very low for h: kr ~ gamma g dz/c0^2)
  bool series_covers_list = false;
  Fourtakas2019(const PairInput& in, const PairModel& m, double list_radius)
      : coeff(2.0 * m.delta * in.h * in.c0),
        mass(in.mass),
        rho0(in.rho0),
        coeff_per_h(2.0 * m.delta * in.c0),
        tait_root_minus_one(in.eos_gamma) {
    double k2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      k[d] = -in.rho0 * in.gravity[d] / in.eos_b;
      k2 += k[d] * k[d];
    }
    series_covers_list = std::sqrt(k2) * list_radius < TaitRootMinusOne::kSeriesLimit;
  }
  bool vector_safe() const { return series_covers_list; }
  template <bool SeriesOnly, int Dim, bool Variable>
  void terms(const Pair<Dim, Variable>& p, double& to_i, double& to_j) const {
    double kr = 0.0;
    for (int d = 0; d < Dim; ++d) kr += k[d] * p.r[d];
    // hydrostatic rho_j - rho_i from the inverse Tait EOS, and rho_i - rho_j (k . r_ji = -kr)
    double root_ij = 0.0, root_ji = 0.0;
    if constexpr (SeriesOnly)
      tait_root_minus_one.series_plus_minus(kr, root_ij, root_ji);
    else
      tait_root_minus_one.at_plus_minus(kr, root_ij, root_ji);
    const double drho = p.rho_j - p.rho_i;
    if constexpr (Variable) {
      const double common = coeff_per_h * p.h * (-p.r2 * p.fac) * p.inv_r2_eta2;
      to_i = common * p.m_j * (drho - rho0 * root_ij) * p.inv_rho_j;
      to_j = common * p.m_i * (-drho - rho0 * root_ji) * p.inv_rho_i;
    } else {
      const double common = coeff * (-p.r2 * p.fac) * p.inv_r2_eta2 * mass;
      to_i = common * (drho - rho0 * root_ij) * p.inv_rho_j;
      to_j = common * (-drho - rho0 * root_ji) * p.inv_rho_i;
    }
  }
};

// ---- viscosity policies: a symmetric term of the scalar multiplying -m grad W (its force on j
// is minus that on i), and a coefficient of v_ij added to a_i (and of v_ji to a_j) ----
struct NoViscosity {
  static constexpr bool along_velocity = false;
  NoViscosity(const PairInput&, const PairModel&) {}
  template <int Dim, bool Variable>
  double scalar(const Pair<Dim, Variable>&) const {
    return 0.0;
  }
  template <int Dim, bool Variable>
  double velocity_coeff(const Pair<Dim, Variable>&) const {
    return 0.0;
  }
};

struct Monaghan1992 {
  static constexpr bool along_velocity = false;
  double alpha, h;
  Monaghan1992(const PairInput& in, const PairModel& m) : alpha(m.alpha), h(in.h) {}
  template <int Dim, bool Variable>
  double scalar(const Pair<Dim, Variable>& p) const {
    const double mu = (Variable ? p.h : h) * p.vr * p.inv_r2_eta2;
    const double pi_ij = -alpha * 0.5 * (p.c_i + p.c_j) * mu / (0.5 * (p.rho_i + p.rho_j));
    return p.vr < 0.0 ? pi_ij : 0.0;  // approaching pairs only
  }
  template <int Dim, bool Variable>
  double velocity_coeff(const Pair<Dim, Variable>&) const {
    return 0.0;
  }
};

struct LoShao2002 {
  static constexpr bool along_velocity = true;
  // Variable: without the mass, which the pair loop multiplies in (m_j for i, m_i for j)
  double four_nu_m, four_nu;
  LoShao2002(const PairInput& in, const PairModel& m)
      : four_nu_m(4.0 * m.nu * in.mass), four_nu(4.0 * m.nu) {}
  template <int Dim, bool Variable>
  double scalar(const Pair<Dim, Variable>&) const {
    return 0.0;
  }
  template <int Dim, bool Variable>
  double velocity_coeff(const Pair<Dim, Variable>& p) const {
    return (Variable ? four_nu : four_nu_m) * p.r2 * p.fac * p.inv_r2_eta2 / (p.rho_i + p.rho_j);
  }
};

// One particle's sums over its pairs, as a block of i accumulates them (56 bytes in 3D).

// One particle i's neighbours j, a batch at a time, in structure-of-arrays form: a gather copies
// r_ij, v_ij and j's fields in, a vectorised pass computes every pair's terms, and a scalar pass
// adds them to i and j in list order. Each term is the same arithmetic as one pair at a time, in
// the same order, so the results are bit-identical to that. 64 pairs (about 10 KB in 3D) stay in
// L1.
inline constexpr std::size_t kPairBatch = 64;

template <int Dim>
struct alignas(64) PairBatch {
  double r[Dim][kPairBatch], v[Dim][kPairBatch];  // in: r_ij, v_ij
  double rho_j[kPairBatch], inv_rho_j[kPairBatch], p_j[kPairBatch], c_j[kPairBatch];  // in
  double m_j[kPairBatch], h_j[kPairBatch];  // in, variable resolution only
  double r2[kPairBatch];        // out: |r_ij|^2 (a pair in the list's skin has r2 >= 4 h^2)
  double support2[kPairBatch];  // out, variable resolution only: (h_i + h_j)^2
  // out, zero for a pair in the skin: continuity, the viscous rate, diffusion to i and to j, and
  // the force on i (minus that on j)
  double drho[kPairBatch], visc_rate[kPairBatch], diff_i[kPairBatch], diff_j[kPairBatch];
  double f[Dim][kPairBatch];
  // out, variable resolution only: j's continuity term and the force on j (minus it), which
  // differ from i's when the masses do
  double drho_j[kPairBatch], f_j[Dim][kPairBatch];
};

// What the terms of i's pairs share: the model constants and i's own fields (Variable: its
// mass m and smoothing length h; uniform: the scene's).
template <int Dim, class Diffusion, class Visc, bool Variable>
struct PairTerms {
  WendlandC2<Dim> kernel;
  double support2, eta2, m, h;
  const Diffusion& diffusion;
  const Visc& viscosity;
  double rho_i, inv_rho_i, p_i, c_i;

  // The terms of pair l of the batch. SeriesOnly: the diffusion's inverse Tait root by its series
  // alone (no branch, so a loop of these vectorises; valid where Diffusion::vector_safe()).
  template <bool SeriesOnly>
  __attribute__((always_inline)) inline void one(PairBatch<Dim>& b, std::size_t l) const {
    Pair<Dim, Variable> p;
    p.r2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      p.r[d] = b.r[d][l];
      p.r2 += p.r[d] * p.r[d];
    }
    p.vr = 0.0;
    for (int d = 0; d < Dim; ++d) {
      p.v[d] = b.v[d][l];
      p.vr += p.v[d] * p.r[d];
    }
    double support2_ij = support2, eta2_ij = eta2;
    p.m_i = m;
    p.m_j = m;
    p.h = h;
    if constexpr (Variable) {
      p.m_j = b.m_j[l];
      p.h = 0.5 * (h + b.h_j[l]);
      support2_ij = 4.0 * p.h * p.h;
      eta2_ij = 0.01 * p.h * p.h;
      b.support2[l] = support2_ij;
    }
    const bool in_support = p.r2 < support2_ij;
    // (a zero fac zeroes every term below)
    if constexpr (Variable)
      p.fac = in_support ? WendlandC2<Dim>::grad_factor_of(std::sqrt(p.r2), 1.0 / p.h) : 0.0;
    else
      p.fac = in_support ? kernel.grad_factor(std::sqrt(p.r2)) : 0.0;
    p.inv_r2_eta2 = 1.0 / (p.r2 + eta2_ij);
    p.rho_i = rho_i;
    p.rho_j = b.rho_j[l];
    p.inv_rho_i = inv_rho_i;
    p.inv_rho_j = b.inv_rho_j[l];
    p.c_i = c_i;
    p.c_j = b.c_j[l];
    b.r2[l] = p.r2;
    // continuity: m_j v_ij . grad_i W_ij, and m_i times the same for j (v_ji . grad_j W_ji)
    if constexpr (Variable) {
      b.drho[l] = p.m_j * p.vr * p.fac;
      b.drho_j[l] = p.m_i * p.vr * p.fac;
    } else {
      b.drho[l] = m * p.vr * p.fac;
    }
    b.visc_rate[l] = in_support ? std::abs(p.h * p.vr * p.inv_r2_eta2) : 0.0;
    double to_i = 0.0, to_j = 0.0;
    diffusion.template terms<SeriesOnly>(p, to_i, to_j);
    b.diff_i[l] = to_i;
    b.diff_j[l] = to_j;
    // momentum: -m_j ((p_i + p_j)/(rho_i rho_j) + Pi_ij) grad_i W_ij on i, and m_i times
    // minus that on j: m_i a_i + m_j a_j = 0
    const double scalar = (p_i + b.p_j[l]) * inv_rho_i * p.inv_rho_j + viscosity.scalar(p);
    if constexpr (Variable) {
      const double s = -scalar * p.fac;
      double f[Dim];
      for (int d = 0; d < Dim; ++d) f[d] = s * p.r[d];
      if constexpr (Visc::along_velocity) {
        const double sv = viscosity.velocity_coeff(p);
        for (int d = 0; d < Dim; ++d) f[d] += sv * p.v[d];
      }
      for (int d = 0; d < Dim; ++d) {
        b.f[d][l] = p.m_j * f[d];
        b.f_j[d][l] = p.m_i * f[d];
      }
    } else {
      const double s = -m * scalar * p.fac;
      double f[Dim];
      for (int d = 0; d < Dim; ++d) f[d] = s * p.r[d];
      if constexpr (Visc::along_velocity) {
        const double sv = viscosity.velocity_coeff(p);
        for (int d = 0; d < Dim; ++d) f[d] += sv * p.v[d];
      }
      for (int d = 0; d < Dim; ++d) b.f[d][l] = f[d];
    }
  }
  // The terms of pairs [0, len), vectorised for the ISA this file is built for.
  template <bool SeriesOnly>
  void compute(PairBatch<Dim>& b, std::size_t len) const {
#pragma omp simd
    for (std::size_t l = 0; l < len; ++l) one<SeriesOnly>(b, l);
  }
};

// The policy types of the models a scene names.
template <DensityDiffusion D>
using DiffusionOf = std::conditional_t<
    D == DensityDiffusion::none, NoDiffusion,
    std::conditional_t<D == DensityDiffusion::molteni2009, Molteni2009, Fourtakas2019>>;
template <Viscosity V>
using ViscosityOf =
    std::conditional_t<V == Viscosity::none, NoViscosity,
                       std::conditional_t<V == Viscosity::monaghan1992, Monaghan1992, LoShao2002>>;

// Particle i's own sums over its pairs, before they join its block buffer.
template <int Dim>
struct OwnSums {
  double drho, diff, vmax;
  double acc[Dim];
  bool near_wall;
};

// Gathers the pairs (i, j) for the `count` neighbours j at `js` from `src` a batch at a time,
// computes their terms and adds them to i and, when TwoSided, to j's sums (sums[j - lo], minus the
// force). A pair in the skin adds zeros (a sum starting at +0 is unchanged by adding
// +-0), so only the wall flags test the support. The force is added to every particle: the
// reduction keeps it only for fluid and body particles.
template <bool TwoSided, int Dim, class Diffusion, class Visc, bool Variable>
__attribute__((always_inline)) inline void add_pairs(
    const PairTerms<Dim, Diffusion, Visc, Variable>& terms, PairBatch<Dim>& batch,
    OwnSums<Dim>& own, bool fluid_i, bool diffuse_boundaries, bool series_only, const double* xi,
    const double* vi, const std::uint32_t* list_js, std::size_t count, const PairInput& src,
    PairSums<Dim>* sums, std::size_t lo) {
  // i's sums in locals while the pairs run (kept in registers; through `own` they were not:
  // 7% slower on the 3D float, bench_float_3d.py)
  double drho = own.drho, diff = own.diff, vmax = own.vmax;
  double acc[Dim];
  for (int d = 0; d < Dim; ++d) acc[d] = own.acc[d];
  bool near_wall = own.near_wall;
  for (std::size_t k0 = 0; k0 < count; k0 += kPairBatch) {
    const std::size_t len = std::min(kPairBatch, count - k0);
    const std::uint32_t* js = list_js + k0;
    for (std::size_t l = 0; l < len; ++l) {
      const std::size_t j = js[l];
      for (int d = 0; d < Dim; ++d) {
        batch.r[d][l] = xi[d] - src.position[j * Dim + d];
        batch.v[d][l] = vi[d] - src.velocity[j * Dim + d];
      }
      batch.rho_j[l] = src.density[j];
      batch.inv_rho_j[l] = src.inv_density[j];
      batch.p_j[l] = src.pressure[j];
      batch.c_j[l] = src.sound_speed[j];
      if constexpr (Variable) {
        batch.m_j[l] = src.particle_mass[j];
        batch.h_j[l] = src.smoothing_length[j];
      }
    }
    if (series_only)
      terms.template compute<true>(batch, len);
    else
      terms.template compute<false>(batch, len);
    for (std::size_t l = 0; l < len; ++l) {
      const std::size_t j = js[l];
      [[maybe_unused]] PairSums<Dim>* sj = TwoSided ? &sums[j - lo] : nullptr;
      drho += batch.drho[l];
      vmax = std::max(vmax, batch.visc_rate[l]);
      if constexpr (TwoSided) {
        sj->drho += Variable ? batch.drho_j[l] : batch.drho[l];
        sj->vmax = std::max(sj->vmax, batch.visc_rate[l]);
      }
      if constexpr (Diffusion::enabled) {
        const bool fluid_j = src.kind[j] == kFluid;
        if (fluid_i && fluid_j) {
          diff += batch.diff_i[l];
          if constexpr (TwoSided) sj->diff += batch.diff_j[l];
        } else if (batch.r2[l] < (Variable ? batch.support2[l] : terms.support2)) {
          if (fluid_i)
            near_wall = true;
          else if constexpr (TwoSided)
            sj->near_wall = 1.0;     // j is the fluid one
          if (diffuse_boundaries) {  // only the boundary end takes its term
            if (!fluid_i)
              diff += batch.diff_i[l];
            else if constexpr (TwoSided)
              sj->diff += batch.diff_j[l];
          }
        }
      }
      for (int d = 0; d < Dim; ++d) {
        acc[d] += batch.f[d][l];
        if constexpr (TwoSided) sj->acc[d] -= Variable ? batch.f_j[d][l] : batch.f[d][l];
      }
    }
  }
  own.drho = drho;
  own.diff = diff;
  own.vmax = vmax;
  for (int d = 0; d < Dim; ++d) own.acc[d] = acc[d];
  own.near_wall = near_wall;
}

}  // namespace

template <int Dim, DensityDiffusion D, Viscosity V, bool Variable>
void pair_block(const PairBlock<Dim>& block) {
  using Diffusion = DiffusionOf<D>;
  using Visc = ViscosityOf<V>;
  using Sums = PairSums<Dim>;
  const NeighbourList& list = *block.list;
  const PairInput& in = *block.in;
  const PairModel& model = *block.model;
  const WendlandC2<Dim> kernel(in.h);
  const double support2 = kernel.support2();
  const double eta2 = 0.01 * in.h * in.h;
  const double m = in.mass;
  const Diffusion diffusion(in, model, list.radius);
  const Visc viscosity(in, model);
  const bool series_only = diffusion.vector_safe();
  const bool diffuse_boundaries = model.diffuse_boundaries;
  const std::uint32_t* index = list.index.data();
  const std::size_t lo = block.lo, hi = block.hi;
  Sums* sums = block.sums;
  PairBatch<Dim> batch;

  for (std::size_t i = lo; i < hi; ++i) {
    const int kind_i = in.kind[i];
    const bool fluid_i = kind_i == kFluid;
    const double* xi = in.position + i * Dim;
    const double* vi = in.velocity + i * Dim;
    const PairTerms<Dim, Diffusion, Visc, Variable> terms{kernel,
                                                          support2,
                                                          eta2,
                                                          Variable ? in.particle_mass[i] : m,
                                                          Variable ? in.smoothing_length[i] : in.h,
                                                          diffusion,
                                                          viscosity,
                                                          in.density[i],
                                                          in.inv_density[i],
                                                          in.pressure[i],
                                                          in.sound_speed[i]};

    // the particles j > i within the support plus a skin, boundary-boundary pairs excluded,
    // in cell order (a fixed order); then i's mirror-image neighbours, which add to i only
    OwnSums<Dim> own{};
    add_pairs<true>(terms, batch, own, fluid_i, diffuse_boundaries, series_only, xi, vi,
                    index + list.begin[i], list.begin[i + 1] - list.begin[i], in, sums, lo);
    if (block.halo_list) {
      const NeighbourList& images = *block.halo_list;
      add_pairs<false>(terms, batch, own, fluid_i, diffuse_boundaries, series_only, xi, vi,
                       images.index.data() + images.begin[i], images.begin[i + 1] - images.begin[i],
                       *block.halo, sums, lo);
    }

    Sums& si = sums[i - lo];
    si.drho += own.drho;
    si.diff += own.diff;
    si.vmax = std::max(si.vmax, own.vmax);
    for (int d = 0; d < Dim; ++d) si.acc[d] += own.acc[d];
    if (own.near_wall) si.near_wall = 1.0;
  }
}

#define WECSPH_PAIR_BLOCK(Dim, D, V)                                                              \
  template void pair_block<Dim, DensityDiffusion::D, Viscosity::V, false>(const PairBlock<Dim>&); \
  template void pair_block<Dim, DensityDiffusion::D, Viscosity::V, true>(const PairBlock<Dim>&);
#define WECSPH_PAIR_BLOCKS(Dim)                       \
  WECSPH_PAIR_BLOCK(Dim, none, none)                  \
  WECSPH_PAIR_BLOCK(Dim, none, monaghan1992)          \
  WECSPH_PAIR_BLOCK(Dim, none, lo_shao2002)           \
  WECSPH_PAIR_BLOCK(Dim, molteni2009, none)           \
  WECSPH_PAIR_BLOCK(Dim, molteni2009, monaghan1992)   \
  WECSPH_PAIR_BLOCK(Dim, molteni2009, lo_shao2002)    \
  WECSPH_PAIR_BLOCK(Dim, fourtakas2019, none)         \
  WECSPH_PAIR_BLOCK(Dim, fourtakas2019, monaghan1992) \
  WECSPH_PAIR_BLOCK(Dim, fourtakas2019, lo_shao2002)
WECSPH_PAIR_BLOCKS(2)
WECSPH_PAIR_BLOCKS(3)
#undef WECSPH_PAIR_BLOCKS
#undef WECSPH_PAIR_BLOCK

}  // namespace wec::sph::WECSPH_PAIR_ISA
