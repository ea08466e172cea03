// The symmetry plane (sph/core/mirror_halo.hpp): the half of a symmetric particle set with its
// mirror images steps as that half does inside the whole set, and the image list is the
// brute-force one.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>

#include "sph/core/mirror_halo.hpp"
#include "sph/core/simulation.hpp"

using namespace wec::sph;

namespace {

constexpr double kPlane = 0.3;  // y of the symmetry plane

SolverSettings settings(bool symmetry) {
  SolverSettings s;
  s.dim = 3;
  s.dp = 0.02;
  s.h = 1.2 * std::sqrt(3.0) * s.dp;
  s.eos = TaitEos{1000.0, 20.0, 7.0};
  s.gravity = {0.0, 0.0, -9.81};
  s.model.diffusion = DensityDiffusion::fourtakas2019;
  s.model.viscosity = Viscosity::monaghan1992;
  s.grid_lower = {-0.1, kPlane - 0.4, -0.1};
  s.grid_upper = {0.7, kPlane + 0.4, 0.5};
  if (symmetry) s.symmetry_y = kPlane;
  return s;
}

// A block of fluid with random velocities on a floor of wall particles, the half above the
// plane first (ids [0, n/2)), then, for the whole set, the mirror of each (id + n/2).
Particles symmetric_block(bool whole) {
  Particles half;
  half.dim = 3;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  const double dp = 0.02;
  for (int k = -3; k < 10; ++k)
    for (int j = 0; j < 12; ++j)
      for (int i = -3; i < 27; ++i) {
        const double x[3] = {(i + 0.5) * dp, kPlane + (j + 0.5) * dp, (k + 0.5) * dp};
        const bool wall = k < 0 || i < 0 || i >= 24;
        const double v[3] = {wall ? 0.0 : u(rng), wall ? 0.0 : u(rng), wall ? 0.0 : u(rng)};
        const double rho = 1000.0 + (wall ? 0.0 : 2.0 * u(rng));
        half.add(x, v, rho, wall ? ParticleKind::wall : ParticleKind::fluid, -1);
      }
  if (!whole) return half;
  Particles all = half;
  for (std::size_t i = 0; i < half.size(); ++i) {
    const double* x = &half.position[3 * i];
    const double* v = &half.velocity[3 * i];
    const double xm[3] = {x[0], 2.0 * kPlane - x[1], x[2]}, vm[3] = {v[0], -v[1], v[2]};
    all.add(xm, vm, half.density[i], static_cast<ParticleKind>(half.kind[i]), half.body[i]);
  }
  return all;
}

Simulation make(bool whole) {
  return Simulation(settings(!whole), symmetric_block(whole), {}, {});
}

struct State {
  std::array<double, 3> x, v;
  double rho;
};
std::map<std::int64_t, State> by_id(const Simulation& sim) {
  std::map<std::int64_t, State> out;
  const Particles& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    State s;
    for (int d = 0; d < 3; ++d) {
      s.x[d] = p.position[3 * i + d];
      s.v[d] = p.velocity[3 * i + d];
    }
    s.rho = p.density[i];
    out[p.id[i]] = s;
  }
  return out;
}

}  // namespace

TEST(MirrorHalo, HalfWithImagesStepsAsTheWholeSymmetricSet) {
  Simulation whole = make(true), half = make(false);
  ASSERT_GT(half.particles().size(), 4096u);  // large enough for the threaded paths
  for (int k = 0; k < 5; ++k) {
    whole.step();
    half.step();
  }
  // the same time steps (the same largest rates, to round-off)
  EXPECT_NEAR(whole.time(), half.time(), 1e-14 * whole.time());
  EXPECT_GT(half.mirror_halo().size(), 0u);
  const auto w = by_id(whole), h = by_id(half);
  double dx = 0.0, dv = 0.0, drho = 0.0, moved = 0.0;
  for (const auto& [id, s] : h) {
    const State& t = w.at(id);
    for (int d = 0; d < 3; ++d) {
      dx = std::max(dx, std::abs(s.x[d] - t.x[d]));
      dv = std::max(dv, std::abs(s.v[d] - t.v[d]));
    }
    drho = std::max(drho, std::abs(s.rho - t.rho));
    moved = std::max(moved, std::abs(s.rho - 1000.0));
  }
  // the sums run in another order (the images' pairs last), so round-off only
  EXPECT_LT(dx, 1e-13);
  EXPECT_LT(dv, 1e-11);
  EXPECT_LT(drho, 1e-9);
  EXPECT_GT(moved, 0.1);  // the densities did change
  // and no particle went through the plane
  for (const auto& [id, s] : h) EXPECT_GT(s.x[1], kPlane) << "particle " << id;
}

TEST(MirrorHalo, ImageListIsTheBruteForceOne) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(0.0, 1.0), uy(0.0, 0.3);
  const std::size_t n = 3000;
  std::vector<double> x(3 * n);
  std::vector<int> kind(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[3 * i] = ux(rng);
    x[3 * i + 1] = kPlane + uy(rng);
    x[3 * i + 2] = ux(rng);
    kind[i] = i % 3 == 0 ? static_cast<int>(ParticleKind::wall) : 0;
  }
  const double radius = 0.11;
  MirrorHalo halo(kPlane, {0, kPlane - 0.3, 0}, {1, kPlane + 0.3, 1}, radius);
  halo.build(x.data(), kind.data(), n, radius);
  std::vector<double> zeros(3 * n, 0.0), ones(n, 1.0);
  PairInput in;
  in.n = n;
  in.position = x.data();
  in.velocity = zeros.data();
  in.density = in.pressure = in.inv_density = in.sound_speed = ones.data();
  in.kind = kind.data();
  halo.refresh(in);
  const PairHalo& ph = halo.pair_halo();
  std::size_t listed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    // the images listed for i, by their source's coordinates
    std::set<std::array<double, 3>> got, want;
    for (std::size_t k = ph.list->begin[i]; k < ph.list->begin[i + 1]; ++k) {
      const double* y = ph.fields.position + 3 * ph.list->index[k];
      got.insert({y[0], y[1], y[2]});
    }
    for (std::size_t j = 0; j < n; ++j) {
      const double m[3] = {x[3 * j], 2.0 * kPlane - x[3 * j + 1], x[3 * j + 2]};
      double r2 = 0.0;
      for (int d = 0; d < 3; ++d) r2 += (x[3 * i + d] - m[d]) * (x[3 * i + d] - m[d]);
      if (r2 < radius * radius && (kind[i] == 0 || kind[j] == 0)) want.insert({m[0], m[1], m[2]});
    }
    EXPECT_EQ(got, want) << "particle " << i;
    listed += got.size();
  }
  EXPECT_GT(listed, 1000u);
}

TEST(MirrorHalo, OneAndTwoThreadsAreBitIdentical) {
  const int before = omp_get_max_threads();
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    Simulation s = make(false);
    for (int k = 0; k < 6; ++k) s.step();
    return s.save();
  };
  const SimulationState one = run(1), two = run(2);
  omp_set_num_threads(before);
  EXPECT_EQ(one.reals.at("position"), two.reals.at("position"));
  EXPECT_EQ(one.reals.at("velocity"), two.reals.at("velocity"));
  EXPECT_EQ(one.reals.at("density"), two.reals.at("density"));
}

TEST(MirrorHalo, RefusesTwoDimensionsAndParticlesBelowThePlane) {
  SolverSettings s = settings(true);
  s.dim = 2;
  Particles p2;
  p2.dim = 2;
  EXPECT_THROW(Simulation(s, p2, {}, {}), std::invalid_argument);
  Particles p = symmetric_block(true);  // half of it below the plane
  EXPECT_THROW(Simulation(settings(true), p, {}, {}), std::invalid_argument);
}

// A fluid particle driven at the plane (and, in the whole set, its mirror twin driven at it from
// the other side): the pair meets on the plane, where the kernel gradient and so their repulsion
// vanish, and passes. The half keeps the twin that is above the plane: its particle is reflected
// back (position and normal velocity), and the half goes on as the whole set's upper half.
// Without the reflection the particle left the half domain (its image pushed it on).
TEST(MirrorHalo, AParticleDrivenThroughThePlaneIsReflectedAsItsTwinComesThrough) {
  Particles half = symmetric_block(false), whole = symmetric_block(true);
  const std::size_t n_half = half.size();
  // the fluid particle of the row next to the plane nearest the block's middle
  std::size_t k = n_half;
  for (std::size_t i = 0; i < n_half; ++i)
    if (half.kind[i] == static_cast<int>(ParticleKind::fluid) &&
        std::abs(half.position[3 * i + 1] - (kPlane + 0.01)) < 1e-12 &&
        std::abs(half.position[3 * i] - 0.25) < 0.011 &&
        std::abs(half.position[3 * i + 2] - 0.09) < 0.011)
      k = i;
  ASSERT_LT(k, n_half);
  auto drive = [&](Particles& p, std::size_t i, double sign) {
    p.position[3 * i + 1] = kPlane + sign * 0.002;
    p.velocity[3 * i + 1] = -sign * 3.0;
  };
  drive(half, k, 1.0);
  drive(whole, k, 1.0);
  drive(whole, k + n_half, -1.0);  // the twin (symmetric_block: the mirror of i is i + n/2)
  Simulation h(settings(true), half, {}, {}), w(settings(false), whole, {}, {});
  for (int s = 0; s < 12; ++s) {
    h.step();
    w.step();
  }
  EXPECT_GT(h.plane_crossings(), 0);
  const auto hs = by_id(h), ws = by_id(w);
  const auto id_k = static_cast<std::int64_t>(k), twin = id_k + static_cast<std::int64_t>(n_half);
  ASSERT_LT(ws.at(id_k).x[1], kPlane) << "the driven particle did not reach the other side";
  double dx = 0.0, dv = 0.0;
  for (const auto& [id, s] : hs) {
    EXPECT_GT(s.x[1], kPlane) << "particle " << id;
    // the whole set's particle above the plane: the same id, or the twin of one that crossed
    const State& t =
        ws.at(id).x[1] > kPlane ? ws.at(id) : ws.at(id + static_cast<std::int64_t>(n_half));
    for (int d = 0; d < 3; ++d) {
      dx = std::max(dx, std::abs(s.x[d] - t.x[d]));
      dv = std::max(dv, std::abs(s.v[d] - t.v[d]));
    }
  }
  EXPECT_GT(ws.at(twin).x[1], kPlane);
  EXPECT_LT(dx, 1e-12);
  EXPECT_LT(dv, 1e-10);
}
