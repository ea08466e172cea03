// The symmetric pair loop (each pair once, added to both ends, summed in fixed blocks) equals the
// textbook per-particle gather over all neighbours, written out here by brute force, for every
// density diffusion and viscosity model, in 2D and 3D; it conserves momentum to round-off and
// does not depend on the thread count. The clouds span several blocks (kPairBlock), so the
// block sums and their reduction are exercised.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

#include "sph/core/neighbour_list.hpp"
#include "sph/core/pair_loop.hpp"
#include "sph/core/particles.hpp"
#include "sph/core/tait_eos.hpp"
#include "sph/core/wendland_c2.hpp"

namespace {

using namespace wec::sph;
constexpr int kFluid = static_cast<int>(ParticleKind::fluid);
constexpr int kWall = static_cast<int>(ParticleKind::wall);
constexpr int kBody = static_cast<int>(ParticleKind::body);

template <int Dim>
struct Cloud {
  std::vector<double> x, v, rho, p, inv_rho, c;
  std::vector<int> kind;
  std::vector<std::uint32_t> fluid_prefix;
  double h = 0.0;
  // variable resolution: each particle's mass and smoothing length (empty: uniform, h and the
  // mass of spacing h/2)
  std::vector<double> mass, smoothing;
  TaitEos eos{1000.0, 20.0, 7.0};
  std::array<double, 3> gravity{0.0, 0.0, 0.0};
  NeighbourList list;
};

// n particles in the unit box, cell-sorted; walls in a strip, bodies scattered among the fluid.
// variable: a random half of them at level 1 (h/2 and 2^-Dim of the mass), as
// sph/core/resolution.hpp makes them, on the variable-resolution neighbour list.
template <int Dim>
Cloud<Dim> make_cloud(std::size_t n, double h, bool walls, unsigned seed, double c0 = 20.0,
                      bool variable = false) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(n * Dim), v(n * Dim), rho(n);
  std::vector<int> kind(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < Dim; ++d) {
      x[i * Dim + d] = u(rng);
      v[i * Dim + d] = u(rng) - 0.5;
    }
    rho[i] = 1000.0 * (1.0 + 0.02 * (u(rng) - 0.5));
    const double w = u(rng);
    kind[i] = walls && x[i * Dim] > 0.85 ? kWall : (w < 0.15 ? kBody : kFluid);
  }
  std::vector<int> level(n, 0);
  if (variable)
    for (auto& l : level) l = u(rng) < 0.5 ? 1 : 0;
  Cloud<Dim> c;
  c.eos.c0 = c0;
  c.h = h;
  c.gravity[Dim - 1] = -9.81;
  const double radius = 2.0 * h * 1.05;               // support plus a skin
  const double skin = variable ? 0.05 * h : 0.1 * h;  // of the finest level's h
  std::array<double, Dim> lo{}, hi{};
  hi.fill(1.0);
  CellList<Dim> cells(lo, hi, variable ? h + skin : radius);
  std::vector<std::size_t> order;
  cells.build(x.data(), n, order);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = order[k];
    for (int d = 0; d < Dim; ++d) {
      c.x.push_back(x[i * Dim + d]);
      c.v.push_back(v[i * Dim + d]);
    }
    c.rho.push_back(rho[i]);
    c.kind.push_back(kind[i]);
    c.p.push_back(c.eos.pressure(rho[i]));
    c.inv_rho.push_back(1.0 / rho[i]);
    c.c.push_back(c.eos.sound_speed(rho[i]));
    if (variable) {
      c.mass.push_back(1000.0 * std::pow(0.5 * h * std::ldexp(1.0, -level[i]), Dim));
      c.smoothing.push_back(h * std::ldexp(1.0, -level[i]));
    }
  }
  c.fluid_prefix.assign(n + 1, 0);
  for (std::size_t k = 0; k < n; ++k)
    c.fluid_prefix[k + 1] = c.fluid_prefix[k] + (c.kind[k] == kFluid);
  if (variable)
    build_variable_neighbour_list<Dim>(cells, c.x.data(), c.kind.data(), c.smoothing.data(),
                                       c.fluid_prefix.data(), n, skin, c.list);
  else
    build_neighbour_list<Dim>(cells, c.x.data(), c.kind.data(), c.fluid_prefix.data(), n, radius,
                              c.list);
  return c;
}

template <int Dim>
PairInput input_of(const Cloud<Dim>& c) {
  PairInput in;
  in.n = c.rho.size();
  in.position = c.x.data();
  in.velocity = c.v.data();
  in.density = c.rho.data();
  in.pressure = c.p.data();
  in.inv_density = c.inv_rho.data();
  in.sound_speed = c.c.data();
  in.kind = c.kind.data();
  in.mass = 1000.0 * std::pow(0.5 * c.h, Dim);
  in.h = c.h;
  if (!c.mass.empty()) {
    in.particle_mass = c.mass.data();
    in.smoothing_length = c.smoothing.data();
  }
  in.c0 = c.eos.c0;
  in.rho0 = c.eos.rho0;
  in.eos_b = c.eos.b();
  in.eos_gamma = c.eos.gamma;
  in.gravity = c.gravity;
  return in;
}

struct Rates {
  std::vector<double> drho, acc, visc;
};

template <int Dim>
Rates run_loop(const Cloud<Dim>& c, const PairModel& model, int threads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  const std::size_t n = c.rho.size();
  Rates r{std::vector<double>(n, -7.0), std::vector<double>(n * Dim, -7.0),
          std::vector<double>(n, -7.0)};
  PairInput in = input_of(c);
  PairOutput out{r.drho.data(), r.acc.data(), r.visc.data()};
  PairScratch scratch;
  select_pair_loop<Dim>(model, !c.mass.empty())(c.list, in, model, scratch, out, nullptr);
  omp_set_num_threads(before);
  return r;
}

// The per-particle gather, every ordered pair i != j in the support, straight from the formulas
// (variable resolution: with h_ij = (h_i + h_j)/2 and m_j).
template <int Dim>
Rates brute_force(const Cloud<Dim>& c, const PairModel& model) {
  const PairInput in = input_of(c);
  const std::size_t n = in.n;
  const bool variable = !c.mass.empty();
  Rates r{std::vector<double>(n, 0.0), std::vector<double>(n * Dim, 0.0),
          std::vector<double>(n, 0.0)};
  for (std::size_t i = 0; i < n; ++i) {
    double diff = 0.0;
    bool near_wall = false;
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j || (c.kind[i] != kFluid && c.kind[j] != kFluid)) continue;
      const double hij = variable ? 0.5 * (c.smoothing[i] + c.smoothing[j]) : in.h;
      const double m = variable ? c.mass[j] : in.mass;
      const WendlandC2<Dim> kernel(hij);
      const double eta2 = 0.01 * hij * hij;
      double rij[Dim], vij[Dim], r2 = 0.0, vr = 0.0;
      for (int d = 0; d < Dim; ++d) {
        rij[d] = c.x[i * Dim + d] - c.x[j * Dim + d];
        vij[d] = c.v[i * Dim + d] - c.v[j * Dim + d];
        r2 += rij[d] * rij[d];
        vr += vij[d] * rij[d];
      }
      if (r2 >= kernel.support2()) continue;
      const double fac = kernel.grad_factor(std::sqrt(r2));
      r.drho[i] += m * vr * fac;
      r.visc[i] = std::max(r.visc[i], std::abs(hij * vr / (r2 + eta2)));
      if (c.kind[i] == kFluid && c.kind[j] != kFluid) near_wall = true;
      const bool diffused = c.kind[i] == kFluid ? c.kind[j] == kFluid : model.diffuse_boundaries;
      if (diffused && model.diffusion != DensityDiffusion::none) {
        double drho = c.rho[j] - c.rho[i];
        if (model.diffusion == DensityDiffusion::fourtakas2019) {
          double dp = 0.0;  // hydrostatic p_j - p_i = rho0 g . (x_j - x_i)
          for (int d = 0; d < Dim; ++d) dp += -in.rho0 * in.gravity[d] * rij[d];
          drho -= in.rho0 * std::expm1(std::log1p(dp / in.eos_b) / in.eos_gamma);
        }
        diff += 2.0 * model.delta * hij * in.c0 * drho * (-r2 * fac) / (r2 + eta2) * m / c.rho[j];
      }
      if (c.kind[i] == kWall) continue;
      double pi = 0.0;
      if (model.viscosity == Viscosity::monaghan1992 && vr < 0.0)
        pi = -model.alpha * 0.5 * (c.c[i] + c.c[j]) * (hij * vr / (r2 + eta2)) /
             (0.5 * (c.rho[i] + c.rho[j]));
      const double s = -m * ((c.p[i] + c.p[j]) / (c.rho[i] * c.rho[j]) + pi) * fac;
      for (int d = 0; d < Dim; ++d) r.acc[i * Dim + d] += s * rij[d];
      if (model.viscosity == Viscosity::lo_shao2002) {
        const double sv = 4.0 * model.nu * m * r2 * fac / ((r2 + eta2) * (c.rho[i] + c.rho[j]));
        for (int d = 0; d < Dim; ++d) r.acc[i * Dim + d] += sv * vij[d];
      }
    }
    if (model.diffusion == DensityDiffusion::molteni2009 && near_wall) diff = 0.0;
    r.drho[i] += diff;
  }
  return r;
}

double max_abs(const std::vector<double>& a) {
  double s = 0.0;
  for (double x : a) s = std::max(s, std::abs(x));
  return s;
}
double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) s = std::max(s, std::abs(a[k] - b[k]));
  return s;
}

std::vector<PairModel> all_models() {
  std::vector<PairModel> models;
  for (auto diffusion :
       {DensityDiffusion::none, DensityDiffusion::molteni2009, DensityDiffusion::fourtakas2019})
    for (auto viscosity : {Viscosity::none, Viscosity::monaghan1992, Viscosity::lo_shao2002}) {
      PairModel m;
      m.diffusion = diffusion;
      m.viscosity = viscosity;
      m.alpha = 0.05;
      m.nu = 1e-3;  // large, so the laminar term is not lost in the pressure term's round-off
      models.push_back(m);
    }
  return models;
}

template <int Dim>
void check_against_brute_force(std::size_t n, double h, bool variable = false) {
  const Cloud<Dim> c = make_cloud<Dim>(n, h, true, 11u + Dim, 20.0, variable);
  ASSERT_GT(n, 2 * kPairBlock);  // several blocks
  for (const PairModel& model : all_models()) {
    SCOPED_TRACE(to_string(model.diffusion) + " + " + to_string(model.viscosity));
    const Rates ref = brute_force(c, model);
    const Rates one = run_loop(c, model, 1), two = run_loop(c, model, 2);
    ASSERT_GT(max_abs(ref.drho), 0.0);
    EXPECT_LT(max_diff(one.drho, ref.drho), 1e-12 * max_abs(ref.drho));
    EXPECT_LT(max_diff(one.acc, ref.acc), 1e-12 * max_abs(ref.acc));
    EXPECT_LT(max_diff(one.visc, ref.visc), 1e-12 * max_abs(ref.visc));
    EXPECT_EQ(one.drho, two.drho);
    EXPECT_EQ(one.acc, two.acc);
    EXPECT_EQ(one.visc, two.visc);
  }
}

TEST(PairLoop, EqualsTheBruteForceGather2D) {
  check_against_brute_force<2>(9000, 0.012);
}
TEST(PairLoop, EqualsTheBruteForceGather3D) {
  check_against_brute_force<3>(9000, 0.04);
}
// Two resolution levels mixed at random: every pair with its own h_ij and masses.
TEST(PairLoop, VariableResolutionEqualsTheBruteForceGather2D) {
  check_against_brute_force<2>(9000, 0.012, true);
}
TEST(PairLoop, VariableResolutionEqualsTheBruteForceGather3D) {
  check_against_brute_force<3>(9000, 0.04, true);
}

// With a low sound speed the hydrostatic term of Fourtakas' diffusion leaves the inverse-Tait
// series' range (|k . r| up to 0.6 here), so the loop takes its exact (scalar) path.
TEST(PairLoop, FourtakasPastItsSeriesRangeEqualsTheBruteForceGather) {
  const Cloud<3> c = make_cloud<3>(9000, 0.04, true, 17u, 3.0);
  for (auto viscosity : {Viscosity::none, Viscosity::monaghan1992, Viscosity::lo_shao2002}) {
    PairModel model;
    model.diffusion = DensityDiffusion::fourtakas2019;
    model.viscosity = viscosity;
    SCOPED_TRACE(to_string(viscosity));
    const Rates ref = brute_force(c, model);
    const Rates one = run_loop(c, model, 1), two = run_loop(c, model, 2);
    EXPECT_LT(max_diff(one.drho, ref.drho), 1e-12 * max_abs(ref.drho));
    EXPECT_LT(max_diff(one.acc, ref.acc), 1e-12 * max_abs(ref.acc));
    EXPECT_EQ(one.drho, two.drho);
  }
}

// The AVX2 build of the pair terms rounds as the baseline does (no FMA): bit-identical results.
template <int Dim>
void check_avx2_against_baseline(double h, bool variable = false) {
  const Cloud<Dim> c = make_cloud<Dim>(9000, h, true, 19u + Dim, 20.0, variable);
  for (const PairModel& model : all_models()) {
    SCOPED_TRACE(to_string(model.diffusion) + " + " + to_string(model.viscosity));
    ASSERT_TRUE(pair_loop_uses_avx2());
    const Rates avx2 = run_loop(c, model, 2);
    setenv("WECSPH_PAIR_LOOP", "baseline", 1);
    ASSERT_FALSE(pair_loop_uses_avx2());
    const Rates baseline = run_loop(c, model, 2);
    unsetenv("WECSPH_PAIR_LOOP");
    ASSERT_GT(max_abs(baseline.acc), 0.0);
    EXPECT_EQ(avx2.drho, baseline.drho);
    EXPECT_EQ(avx2.acc, baseline.acc);
    EXPECT_EQ(avx2.visc, baseline.visc);
  }
}
TEST(PairLoop, Avx2EqualsTheBaselineBitForBit) {
  unsetenv("WECSPH_PAIR_LOOP");
  if (!pair_loop_uses_avx2()) GTEST_SKIP() << "no AVX2 on this CPU or in this build";
  check_avx2_against_baseline<2>(0.012);
  check_avx2_against_baseline<3>(0.04);
  check_avx2_against_baseline<3>(0.04, true);
}

// `boundaries = true`: the boundary particles' density rates take the diffusion term from their
// fluid neighbours; the fluid's rates do not change.
TEST(PairLoop, BoundaryDiffusionChangesTheBoundaryRatesOnly) {
  const Cloud<3> c = make_cloud<3>(9000, 0.04, true, 13u);
  for (auto diffusion : {DensityDiffusion::molteni2009, DensityDiffusion::fourtakas2019}) {
    SCOPED_TRACE(to_string(diffusion));
    PairModel model;
    model.diffusion = diffusion;
    model.viscosity = Viscosity::monaghan1992;
    const Rates plain = run_loop(c, model, 1);
    model.diffuse_boundaries = true;
    const Rates ref = brute_force(c, model);
    const Rates one = run_loop(c, model, 1), two = run_loop(c, model, 2);
    EXPECT_LT(max_diff(one.drho, ref.drho), 1e-12 * max_abs(ref.drho));
    EXPECT_EQ(one.drho, two.drho);
    EXPECT_EQ(one.acc, plain.acc);
    std::size_t boundary_changed = 0;
    for (std::size_t k = 0; k < c.rho.size(); ++k) {
      if (c.kind[k] == kFluid)
        EXPECT_EQ(one.drho[k], plain.drho[k]) << k;
      else
        boundary_changed += one.drho[k] != plain.drho[k];
    }
    EXPECT_GT(boundary_changed, 100u);
  }
}

// sum_i m_i a_i over the cloud is zero to round-off (uniform: every m_i the same).
void check_momentum(const Cloud<3>& c) {
  for (const PairModel& model : all_models()) {
    SCOPED_TRACE(to_string(model.diffusion) + " + " + to_string(model.viscosity));
    const Rates r = run_loop(c, model, 2);
    for (int d = 0; d < 3; ++d) {
      double sum = 0.0, scale = 0.0;
      for (std::size_t i = 0; i < c.rho.size(); ++i) {
        const double m = c.mass.empty() ? 1.0 : c.mass[i];
        sum += m * r.acc[i * 3 + d];
        scale += std::abs(m * r.acc[i * 3 + d]);
      }
      ASSERT_GT(scale, 0.0);
      EXPECT_LT(std::abs(sum), 1e-13 * scale) << "component " << d;
    }
  }
}

// Without walls (which take no force) every pair's forces are equal and opposite.
TEST(PairLoop, ConservesMomentumToRoundOff) {
  check_momentum(make_cloud<3>(9000, 0.04, false, 5u));
}
// Variable resolution: m_i a_i + m_j a_j = 0 for every pair, so sum_i m_i a_i = 0.
TEST(PairLoop, VariableResolutionConservesMomentumToRoundOff) {
  check_momentum(make_cloud<3>(9000, 0.04, false, 5u, 20.0, true));
}

}  // namespace
