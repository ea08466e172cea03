#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "rom/hydrostatics.hpp"
#include "rom/surface_clipping.hpp"

using wec::geometry::DeviceGeometry;
using wec::geometry::FloatShape;
using wec::rom::Submerged;

namespace {
struct Pose {
  double theta, eta;
};
// The cap case (upright-ish, water across the sphere) and two general ones: the water plane
// across the cylinder of a tilted float, and across the hemisphere rim.
const std::vector<Pose> poses = {{0.0, 0.0}, {-0.2, 0.0}, {0.15, 0.3}};

// Relative error of the inscribed polyhedron's submerged volume against the exact value.
double mesh_error(const DeviceGeometry& g, int n, const Pose& p, double& centroid_error) {
  const Submerged exact = wec::rom::submerged_by_slices(g, p.theta, p.eta);
  Submerged m;
  if (g.is_2d()) {
    m = wec::rom::clip_below(wec::rom::transformed(wec::rom::float_polygon(g, n), g, p.theta),
                             p.eta);
  } else {
    m = wec::rom::clip_below(wec::rom::float_mesh(g, n).transformed(g, p.theta), p.eta);
  }
  centroid_error = (m.centroid - exact.centroid).norm() / g.radius;
  return std::abs(m.volume / exact.volume - 1.0);
}

void check_convergence(const DeviceGeometry& g, const char* name) {
  for (const Pose& p : poses) {
    std::vector<double> err, cerr;
    const std::vector<int> ns = {16, 32, 64, 128, 256};
    for (int n : ns) {
      double ce;
      err.push_back(mesh_error(g, n, p, ce));
      cerr.push_back(ce);
    }
    std::printf("%s θ = %5.2f η = %4.2f: volume error", name, p.theta, p.eta);
    for (std::size_t i = 0; i < ns.size(); ++i) std::printf(" n=%d %.2e", ns[i], err[i]);
    std::printf("  orders");
    for (std::size_t i = 1; i < ns.size(); ++i)
      std::printf(" %.2f", std::log(err[i - 1] / err[i]) / std::log(2.0));
    std::printf("  centroid error n=256 %.1e\n", cerr.back());
    // second order: each halving of the facet size cuts the error about fourfold
    for (std::size_t i = 2; i < ns.size(); ++i) {
      const double order = std::log(err[i - 1] / err[i]) / std::log(2.0);
      EXPECT_NEAR(order, 2.0, 0.3) << name << " theta " << p.theta << " n " << ns[i];
    }
    EXPECT_LT(err.back(), 5e-4);
    EXPECT_LT(cerr.back(), 1e-3);
  }
}
}  // namespace

TEST(HydrostaticsClipping, ClosedMeshEnclosesTheFloatVolume) {
  const DeviceGeometry g = DeviceGeometry::wavestar_1to10();
  const auto mesh = wec::rom::float_mesh(g, 256);
  EXPECT_NEAR(mesh.volume() / g.float_volume(), 1.0, 2e-4);
  EXPECT_GT(mesh.volume(), 0.0);  // outward orientation
  // fully submerged / fully dry through the clipper
  EXPECT_NEAR(wec::rom::clip_below(mesh, 10.0).volume, mesh.volume(), 1e-12);
  EXPECT_EQ(wec::rom::clip_below(mesh, -10.0).volume, 0.0);
}

TEST(HydrostaticsClipping, TriangulatedClipperConvergesToTheExactFloat3D) {
  check_convergence(DeviceGeometry::wavestar_1to10(), "3D");
}

TEST(HydrostaticsClipping, PolygonClipperConvergesToTheExactSection2D) {
  DeviceGeometry g = DeviceGeometry::wavestar_1to10();
  g.shape = FloatShape::CylinderSection2D;
  check_convergence(g, "2D");
}
