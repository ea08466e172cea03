// Particle shifting (particle_shifting.hpp says what and why). The default model of a scene is
// skillen2013 (sph/scene/effect_builders.cpp), as measured on still water across a zone of
// 0.01 m in 0.02 m water (tests/sph/cases/test_variable_resolution.cpp, docs/VALIDATION.md): both
// models stop the fine particles leaving the zone, but sun2017 with its reference speed keeps
// shifting water at rest, and the continuity equation does not move the densities with the
// particles, so the pressure drifts off hydrostatic (+4% to +12% after 2 s, for U from 0.1 to 1
// times sqrt(g H)); skillen2013 shifts in proportion to each particle's speed, so its shifts
// fade as the water comes to rest and the pressure stays within 1%.
#include "sph/core/particle_shifting.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sph/core/pair_blocks.hpp"
#include "sph/core/particles.hpp"
#include "sph/core/wendland_c2.hpp"

namespace wec::sph {

std::string to_string(ShiftingModel m) {
  switch (m) {
    case ShiftingModel::none:
      return "none";
    case ShiftingModel::sun2017:
      return "sun2017";
    case ShiftingModel::skillen2013:
      return "skillen2013";
  }
  return "?";
}

namespace {

constexpr int kFluid = static_cast<int>(ParticleKind::fluid);

// One particle's sums: sun2017's or skillen2013's weighted grad C, the plain grad C (the surface
// normal's direction) and div r.
template <int Dim>
struct ShiftSums {
  double weighted[Dim], grad[Dim], div;
};

// Monaghan's (2000) anti-clumping weight 1 + R (W(r)/W(dx))^n, R = 0.2, n = 4, of the Wendland
// kernel of h: W(r)/W(dx) = f(r/h)/f(dx/h) with f(q) = (1 - q/2)^4 (2q + 1).
struct ClumpWeight {
  double inv_f_dx = 0.0;
  explicit ClumpWeight(double dx_over_h) : inv_f_dx(1.0 / f(dx_over_h)) {}
  static double f(double q) {
    const double a = 1.0 - 0.5 * q, a2 = a * a;
    return a2 * a2 * (2.0 * q + 1.0);
  }
  double operator()(double q) const {
    const double w = f(q) * inv_f_dx, w2 = w * w;
    return 1.0 + 0.2 * w2 * w2;
  }
};

// Adds the pair (i, j) to i's sums and, when TwoSided, to j's (grad_j W_ji = -grad_i W_ij).
template <bool TwoSided, bool Weighted, int Dim>
void add_pair(const PairInput& in, const PairInput& src, std::size_t i, std::size_t j,
              const ClumpWeight& weight, ShiftSums<Dim>& si, ShiftSums<Dim>* sj) {
  double r[Dim], r2 = 0.0;
  for (int d = 0; d < Dim; ++d) {
    r[d] = in.position[i * Dim + d] - src.position[j * Dim + d];
    r2 += r[d] * r[d];
  }
  const bool variable = in.particle_mass != nullptr;
  const double h = variable ? 0.5 * (in.smoothing_length[i] + src.smoothing_length[j]) : in.h;
  if (!(r2 < 4.0 * h * h)) return;  // in the list's skin
  const double dist = std::sqrt(r2);
  const double fac = WendlandC2<Dim>::grad_factor_of(dist, 1.0 / h);
  const double w = Weighted ? weight(dist / h) : 1.0;
  const double v_j = (variable ? src.particle_mass[j] : src.mass) * src.inv_density[j];
  for (int d = 0; d < Dim; ++d) {
    si.weighted[d] += v_j * w * fac * r[d];
    si.grad[d] += v_j * fac * r[d];
  }
  si.div -= v_j * fac * r2;
  if constexpr (TwoSided) {
    const double v_i = (variable ? in.particle_mass[i] : in.mass) * in.inv_density[i];
    for (int d = 0; d < Dim; ++d) {
      sj->weighted[d] -= v_i * w * fac * r[d];
      sj->grad[d] -= v_i * fac * r[d];
    }
    sj->div -= v_i * fac * r2;
  }
}

template <int Dim, bool Weighted>
void shift_sums(const NeighbourList& list, const PairInput& in, const PairHalo* halo,
                double dx_over_h, ShiftingScratch& scratch, ShiftSums<Dim>* total) {
  using Sums = ShiftSums<Dim>;
  const ClumpWeight weight(dx_over_h);
  const std::uint32_t* index = list.index.data();
  // the pair loop's fixed blocks (pair_blocks.hpp): the sums do not depend on the thread count
  sum_over_pair_blocks<Sums>(
      list, in.n, scratch.blocks,
      [&](std::size_t lo, std::size_t hi, Sums* sums) {
        for (std::size_t i = lo; i < hi; ++i) {
          for (std::size_t k = list.begin[i]; k < list.begin[i + 1]; ++k) {
            const std::size_t j = index[k];
            add_pair<true, Weighted, Dim>(in, in, i, j, weight, sums[i - lo], &sums[j - lo]);
          }
          if (halo)  // the images add to i only
            for (std::size_t k = halo->list->begin[i]; k < halo->list->begin[i + 1]; ++k)
              add_pair<false, Weighted, Dim>(in, halo->fields, i, halo->list->index[k], weight,
                                             sums[i - lo], nullptr);
        }
      },
      [](Sums& t, const Sums& part) {
        for (int d = 0; d < Dim; ++d) {
          t.weighted[d] += part.weighted[d];
          t.grad[d] += part.grad[d];
        }
        t.div += part.div;
      },
      [&](std::size_t k, const Sums& t) { total[k] = t; });
}

}  // namespace

template <int Dim>
void shifting_displacement(const NeighbourList& list, const PairInput& in, const PairHalo* halo,
                           const ShiftingSettings& settings, double dt, double dx_over_h,
                           ShiftingScratch& scratch, double* shift) {
  if (!settings.enabled())
    throw std::invalid_argument("shifting_displacement: no shifting model chosen");
  using Sums = ShiftSums<Dim>;
  scratch.total.resize(in.n * (sizeof(Sums) / sizeof(double)));
  Sums* sums = reinterpret_cast<Sums*>(scratch.total.data());
  const bool sun = settings.model == ShiftingModel::sun2017;
  if (sun)
    shift_sums<Dim, true>(list, in, halo, dx_over_h, scratch, sums);
  else
    shift_sums<Dim, false>(list, in, halo, dx_over_h, scratch, sums);
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(in.n);
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::ptrdiff_t si = 0; si < n; ++si) {
    const std::size_t i = static_cast<std::size_t>(si);
    double* s = shift + i * Dim;
    for (int d = 0; d < Dim; ++d) s[d] = 0.0;
    if (in.kind[i] != kFluid) continue;
    const Sums& t = sums[i];
    // dr = -A h_i U dt (weighted) grad C, U the reference speed (sun2017) or |v_i| (skillen2013)
    double speed = settings.speed;
    if (!sun) {
      double v2 = 0.0;
      for (int d = 0; d < Dim; ++d) v2 += in.velocity[i * Dim + d] * in.velocity[i * Dim + d];
      speed = std::sqrt(v2);
    }
    const double h = in.particle_mass ? in.smoothing_length[i] : in.h;
    const double scale = -settings.coefficient * h * speed * dt;
    for (int d = 0; d < Dim; ++d) s[d] = scale * t.weighted[d];
    // at the free surface: only the part along the surface (normal along grad C)
    if (t.div < settings.surface_divergence) {
      double g2 = 0.0, sg = 0.0;
      for (int d = 0; d < Dim; ++d) {
        g2 += t.grad[d] * t.grad[d];
        sg += s[d] * t.grad[d];
      }
      if (g2 > 0.0)
        for (int d = 0; d < Dim; ++d) s[d] -= sg / g2 * t.grad[d];
    }
  }
}

template void shifting_displacement<2>(const NeighbourList&, const PairInput&, const PairHalo*,
                                       const ShiftingSettings&, double, double, ShiftingScratch&,
                                       double*);
template void shifting_displacement<3>(const NeighbourList&, const PairInput&, const PairHalo*,
                                       const ShiftingSettings&, double, double, ShiftingScratch&,
                                       double*);

}  // namespace wec::sph
