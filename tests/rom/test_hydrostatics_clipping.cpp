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

namespace {
// Turn a mesh about p0 by φ in the (x, z) plane (counter-clockwise).
Eigen::Vector3d turn(const Eigen::Vector3d& v, const Eigen::Vector3d& p0, double phi) {
  const Eigen::Vector3d d = v - p0;
  return p0 + Eigen::Vector3d(std::cos(phi) * d.x() - std::sin(phi) * d.z(), d.y(),
                              std::sin(phi) * d.x() + std::cos(phi) * d.z());
}
}  // namespace

TEST(HydrostaticsClipping, SlopedWaterPlaneAgreesWithTheTurnedMesh) {
  // The float below the plane z = η + s (x − x_c0) is the float turned by −atan(s) about a point
  // of the plane, below the level plane through that point, turned back.
  const DeviceGeometry g = DeviceGeometry::wavestar_1to10();
  const auto body = wec::rom::float_mesh(g, 256);
  for (double slope : {-0.15, 0.08, 0.3})
    for (double theta : {-0.2, 0.0, 0.15})
      for (double eta : {-0.1, 0.05, 0.3}) {
        const Eigen::Vector3d p0(g.sphere_centre.x(), 0.0, eta);
        const double beta = std::atan(slope);
        auto mesh = body.transformed(g, theta);
        for (auto& v : mesh.vertices) v = turn(v, p0, -beta);
        Submerged m = wec::rom::clip_below(mesh, eta);
        m.centroid = turn(m.centroid, p0, beta);
        const Submerged exact = wec::rom::submerged_by_slices(g, theta, eta, slope);
        ASSERT_GT(exact.volume, 0.0);
        // thin caps have a large relative facet error: compare against the whole float's volume
        EXPECT_NEAR(m.volume, exact.volume, 5e-4 * g.float_volume())
            << slope << " " << theta << " " << eta;
        EXPECT_LT((m.centroid - exact.centroid).norm(), 1e-3)
            << slope << " " << theta << " " << eta;
        Submerged cap;
        if (wec::rom::submerged_by_cap(g, theta, eta, cap, slope)) {
          EXPECT_NEAR(cap.volume / exact.volume, 1.0, 1e-12);
          EXPECT_LT((cap.centroid - exact.centroid).norm(), 1e-12);
        }
      }
}

TEST(HydrostaticsClipping, SlopedPlaneMomentIsThePressureIntegral) {
  // Fully submerged under a sloped plane: the buoyancy moment equals the virtual work of
  // p = ρ g (η + s (x − x_c0) − z) on the closed mesh, −∮ p n·(dr/dθ) dS, integrated with the
  // edge-midpoint rule (exact for the quadratic integrand on each flat triangle).
  const DeviceGeometry g = DeviceGeometry::wavestar_1to10();
  const wec::rom::Hydrostatics hs(g, 1000.0, 9.81);
  const auto body = wec::rom::float_mesh(g, 256);
  for (double slope : {-0.2, 0.0, 0.25})
    for (double theta : {-0.3, 0.1}) {
      const double eta = 2.5;
      const auto mesh = body.transformed(g, theta);
      auto p = [&](const Eigen::Vector3d& r) {
        return 1000.0 * 9.81 * (eta + slope * (r.x() - g.sphere_centre.x()) - r.z());
      };
      auto drdtheta = [&](const Eigen::Vector3d& r) {  // rigid rotation about the hinge
        return Eigen::Vector3d(-(r.z() - g.hinge.z()), 0.0, r.x() - g.hinge.x());
      };
      double work = 0.0;
      for (const auto& t : mesh.triangles) {
        const auto &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
        const Eigen::Vector3d area_n = 0.5 * (b - a).cross(c - a);
        for (const Eigen::Vector3d& q :
             {Eigen::Vector3d(0.5 * (a + b)), Eigen::Vector3d(0.5 * (b + c)),
              Eigen::Vector3d(0.5 * (c + a))})
          work -= p(q) * area_n.dot(drdtheta(q)) / 3.0;
      }
      EXPECT_NEAR(work / hs.buoyancy_moment(theta, eta, slope), 1.0, 1e-3)
          << "slope " << slope << " theta " << theta;
    }
}
