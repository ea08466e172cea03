// Modified dynamic boundary conditions: ghost nodes are mirror images through the wall, the
// boundary density is the fluid's extrapolated from around the ghost node (exact for a linear
// field), and a run with mdbc resumes bit-identically, a moving body's ghosts turning with it.
#include <gtest/gtest.h>

#include <cmath>

#include "common/input/parameter_dictionary.hpp"
#include "sph/core/mdbc.hpp"
#include "sph/core/particles.hpp"
#include "sph/geometry/ghost_node.hpp"
#include "sph/scene/scene.hpp"
#include "tests/sph/scene_run.hpp"

using namespace wec::sph;
namespace geo = wec::geometry;
namespace st = wec::sph::scenetest;

TEST(GhostNode, IsTheMirrorImageThroughTheNearestSurface) {
  const auto disc = geo::sphere({0.0, 0.0, 0.0}, 1.0);
  // 0.3 inside along (0.6, 0, 0.8): the ghost is 0.3 outside on the same ray
  const Eigen::Vector3d p = 0.7 * Eigen::Vector3d(0.6, 0.0, 0.8);
  const Eigen::Vector3d g = p + geo::ghost_offset(*disc, p, 2);
  EXPECT_NEAR((g - 1.3 * Eigen::Vector3d(0.6, 0.0, 0.8)).norm(), 0.0, 1e-8);
  // a tank wall particle outside the interior's corner mirrors through the corner
  const auto interior = geo::box({0.0, -1e6, 0.0}, {2.0, 1e6, 1.0});
  const Eigen::Vector3d corner_wall(-0.015, 0.0, -0.005);
  EXPECT_NEAR((corner_wall + geo::ghost_offset_into(*interior, corner_wall, 2) -
               Eigen::Vector3d(0.015, 0.0, 0.005))
                  .norm(),
              0.0, 1e-8);
  // below the floor, away from corners: straight up through the floor
  const Eigen::Vector3d floor_wall(1.0, 0.0, -0.025);
  EXPECT_NEAR(
      (geo::ghost_offset_into(*interior, floor_wall, 2) - Eigen::Vector3d(0, 0, 0.05)).norm(), 0.0,
      1e-8);
  // on a medial axis (the middle of a plate) there is no direction: no offset
  const auto plate = geo::box({-1.0, -1.0, -0.1}, {1.0, 1.0, 0.1});
  EXPECT_EQ(geo::ghost_offset(*plate, Eigen::Vector3d(0.0, 0.0, 0.0), 3).norm(), 0.0);
}

namespace {

// 2D: fluid on the lattice over z > 0 with density rho(x, z), three wall rows below z = 0.
struct Floor {
  double dp = 0.01, h = 1.2 * std::sqrt(2.0) * 0.01, rho0 = 1000.0;
  Particles p;
  std::vector<double> ghost;
  template <class Rho>
  explicit Floor(Rho rho, int fluid_rows = 12) {
    p.dim = 2;
    const double v[2] = {0.0, 0.0};
    for (int i = -20; i < 20; ++i) {
      for (int j = 0; j < fluid_rows; ++j) {
        const double x[2] = {(i + 0.5) * dp, (j + 0.5) * dp};
        p.add(x, v, rho(x[0], x[1]), ParticleKind::fluid, -1);
        ghost.insert(ghost.end(), {0.0, 0.0});
      }
      for (int j = 1; j <= 3; ++j) {
        const double x[2] = {(i + 0.5) * dp, (0.5 - j) * dp};
        p.add(x, v, rho0, ParticleKind::wall, 0);
        ghost.insert(ghost.end(), {x[0], -x[1]});  // mirrored through z = 0
      }
    }
  }
  std::vector<double> boundary_density() {
    const double radius = 2.0 * h + 0.1 * h;
    CellList<2> cells({-0.5, -0.5}, {0.5, 0.5}, radius);
    std::vector<std::size_t> order;
    cells.build(p.position.data(), p.size(), order);
    // sort positions, kinds, densities and ghosts into cell order
    Particles s = p;
    std::vector<double> g(ghost.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      for (int d = 0; d < 2; ++d) {
        s.position[2 * k + d] = p.position[2 * order[k] + d];
        g[2 * k + d] = ghost[2 * order[k] + d];
      }
      s.density[k] = p.density[order[k]];
      s.kind[k] = p.kind[order[k]];
    }
    NeighbourList list;
    build_ghost_list<2>(cells, s.position.data(), s.kind.data(), g.data(), s.size(), radius, list);
    MdbcInput in;
    in.n = s.size();
    in.position = s.position.data();
    in.ghost = g.data();
    in.kind = s.kind.data();
    in.mass = rho0 * dp * dp;
    in.h = h;
    in.rho0 = rho0;
    mdbc_boundary_density<2>(list, in, s.density.data());
    std::vector<double> out(p.size());
    for (std::size_t k = 0; k < order.size(); ++k) out[order[k]] = s.density[k];
    return out;
  }
};

}  // namespace

TEST(Mdbc, ExtrapolatesALinearDensityFieldExactly) {
  auto rho = [](double x, double z) { return 1010.0 + 40.0 * x - 60.0 * z; };
  Floor f(rho);
  const auto out = f.boundary_density();
  int checked = 0;
  for (std::size_t i = 0; i < f.p.size(); ++i) {
    if (f.p.is_fluid(i)) continue;
    const double x = f.p.position[2 * i], z = f.p.position[2 * i + 1];
    if (std::abs(x) > 0.1) continue;  // away from the ends of the fluid strip
    EXPECT_NEAR(out[i], rho(x, z), 1e-9 * rho(x, z)) << "wall particle at " << x << ", " << z;
    ++checked;
  }
  EXPECT_EQ(checked, 60);
  // the fluid is only read
  for (std::size_t i = 0; i < f.p.size(); ++i) {
    if (!f.p.is_fluid(i)) continue;
    ASSERT_EQ(out[i], f.p.density[i]);
  }
}

TEST(Mdbc, FallsBackToShepardThenToTheReferenceDensity) {
  // a single fluid row: every ghost sees its fluid on one line, where the first-order
  // correction is singular, so each wall particle takes the Shepard mean, here 1020
  Floor f([](double, double) { return 1020.0; }, 1);
  const auto out = f.boundary_density();
  for (std::size_t i = 0; i < f.p.size(); ++i) {
    if (f.p.is_fluid(i) || std::abs(f.p.position[2 * i]) > 0.1) continue;
    EXPECT_NEAR(out[i], 1020.0, 1e-9) << "z = " << f.p.position[2 * i + 1];
  }
  // fluid below the reference density never pulls: rho0
  Floor low([](double, double) { return 990.0; });
  const auto out_low = low.boundary_density();
  for (std::size_t i = 0; i < low.p.size(); ++i) {
    if (low.p.is_fluid(i)) continue;
    EXPECT_EQ(out_low[i], 1000.0);
  }
}

TEST(Mdbc, ARunWithAMovingBodyResumesBitIdentically) {
  st::SingleThread one;
  auto make = [] {
    auto d = wec::input::Dictionary::from_file(st::case_file("wavestar_forced_2d.toml"));
    d->set("domain.dp=0.1");
    d->set("domain.boundary=mdbc");
    return build_scene(*d);
  };
  Scene a = make(), b = make();
  for (int k = 0; k < 60; ++k) a.simulation->step();
  const SimulationState mid = a.simulation->save();
  ASSERT_TRUE(mid.reals.count("ghost_list_position"));
  b.simulation->restore(mid);
  for (int k = 0; k < 60; ++k) {
    a.simulation->step();
    b.simulation->step();
  }
  EXPECT_EQ(a.simulation->particles().position, b.simulation->particles().position);
  EXPECT_EQ(a.simulation->particles().density, b.simulation->particles().density);
  // the body turned, and its boundary densities are the fluid's (above rho0 under water)
  const auto& p = a.simulation->particles();
  double max_rho = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == static_cast<int>(ParticleKind::body))
      max_rho = std::max(max_rho, p.density[i]);
  EXPECT_GT(max_rho, 1001.0);
}
