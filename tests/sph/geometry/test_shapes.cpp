#include "sph/geometry/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "sph/geometry/fill.hpp"

using namespace wec::geometry;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {
double filled_measure(const Shape& s, const Lattice& l) {
  return static_cast<double>(fill_solid(s, l).size()) * l.cell_volume();
}
}  // namespace

TEST(Shapes, PrimitiveDistancesAreExact) {
  auto b = box(Vector3d(0, 0, 0), Vector3d(2, 2, 2));
  EXPECT_NEAR(b->sdf(Vector3d(1, 1, 1)), -1.0, 1e-14);
  EXPECT_NEAR(b->sdf(Vector3d(3, 1, 1)), 1.0, 1e-14);
  EXPECT_NEAR(b->sdf(Vector3d(3, 3, 1)), std::sqrt(2.0), 1e-14);
  auto s = sphere(Vector3d(1, 2, 3), 0.5);
  EXPECT_NEAR(s->sdf(Vector3d(1, 2, 4)), 0.5, 1e-14);
  EXPECT_NEAR(s->sdf(Vector3d(1, 2, 3)), -0.5, 1e-14);
  // cylinder along a tilted axis: radial and end-cap distances
  const Vector3d a(0, 0, 0), e = Vector3d(1, 1, 0).normalized();
  auto c = cylinder(a, a + 2 * e, 0.3);
  const Vector3d radial = Vector3d(0, 0, 1);
  EXPECT_NEAR(c->sdf(a + e + radial), 0.7, 1e-12);
  EXPECT_NEAR(c->sdf(a + e), -0.3, 1e-12);
  EXPECT_NEAR(c->sdf(a - 0.5 * e), 0.5, 1e-12);
  EXPECT_NEAR(c->sdf(a + 1.9 * e), -0.1, 1e-12);
  // polygon: unit square in x-z, distances inside, outside, at a corner
  auto sq = polygon_prism({Vector2d(0, 0), Vector2d(1, 0), Vector2d(1, 1), Vector2d(0, 1)},
                          -INFINITY, INFINITY);
  EXPECT_NEAR(sq->sdf(Vector3d(0.5, 7, 0.5)), -0.5, 1e-14);
  EXPECT_NEAR(sq->sdf(Vector3d(2, 0, 0.5)), 1.0, 1e-14);
  EXPECT_NEAR(sq->sdf(Vector3d(2, 0, 2)), std::sqrt(2.0), 1e-14);
}

TEST(Shapes, BoxFillCountIsExactIn2DAnd3D) {
  auto b = box(Vector3d(0, -0.25, 0), Vector3d(1.0, 0.25, 0.3));  // 2D: the y = 0 slice
  const double dp = 0.01;
  EXPECT_EQ(fill_solid(*b, Lattice::centred(2, dp)).size(), 100u * 30u);
  EXPECT_EQ(fill_solid(*b, Lattice::centred(3, dp)).size(), 100u * 50u * 30u);
}

TEST(Shapes, DiscSphereAndCylinderMeasures) {
  const double r = 0.2, dp = 0.01;
  auto s = sphere(Vector3d(0.503, 0.0, 0.41), r);
  EXPECT_NEAR(filled_measure(*s, Lattice::centred(2, dp)) / (M_PI * r * r), 1.0, 0.005);
  EXPECT_NEAR(filled_measure(*s, Lattice::centred(3, dp)) / (4.0 / 3.0 * M_PI * r * r * r), 1.0,
              0.01);
  const Vector3d a(0.1, 0.1, 0.1), b(0.6, 0.4, 0.5);
  auto c = cylinder(a, b, 0.1);
  EXPECT_NEAR(filled_measure(*c, Lattice::centred(3, dp)) / (M_PI * 0.01 * (b - a).norm()), 1.0,
              0.02);
}

TEST(Shapes, WedgeSectionArea) {
  WedgeSection w;
  w.keel = Vector2d(0.5, 0.2);
  w.deadrise = 30.0 * M_PI / 180;
  w.breadth = 0.5;
  EXPECT_NEAR(w.area(), 0.0625 * std::tan(w.deadrise), 1e-15);
  const Lattice l = Lattice::centred(2, 0.002);
  EXPECT_NEAR(filled_measure(*wedge(w), l) / w.area(), 1.0, 0.01);
  w.side_height = 0.1;  // Zhao et al. 1996 section: knuckles and vertical sides
  EXPECT_NEAR(filled_measure(*wedge(w), l) / w.area(), 1.0, 0.01);
  // the keel is the lowest point: nothing below it, something just above it
  EXPECT_GT(wedge(w)->sdf(Vector3d(0.5, 0, 0.19)), 0.0);
  EXPECT_LT(wedge(w)->sdf(Vector3d(0.5, 0, 0.201)), 0.0);
  EXPECT_THROW(wedge(WedgeSection{Vector2d(0, 0), 0.0, 0.1, 0.0}), ShapeError);
}

TEST(Shapes, FloatVolumeAndSection) {
  FloatBody f;  // the 1:10 float: R = 0.5, cylinder 0.22 m above the centre
  auto body = float_body(f);
  EXPECT_NEAR(filled_measure(*body, Lattice::centred(3, 0.02)) / f.volume_3d(), 1.0, 0.01);
  EXPECT_NEAR(filled_measure(*body, Lattice::centred(2, 0.005)) / f.area_2d(), 1.0, 0.005);
  // lowest point is the bottom of the hemisphere; top of the cylinder at centre + 0.22
  EXPECT_NEAR(body->sdf(Vector3d(5.0, 0, -0.5)), 0.1, 1e-12);
  EXPECT_NEAR(body->sdf(Vector3d(5.0, 0, 0.42)), 0.1, 1e-12);
  EXPECT_LT(body->sdf(Vector3d(5.0, 0, 0.3)), 0.0);
  // no inner surface where the hemisphere meets the cylinder: the centre lies 0.22 m (the top)
  // deep, and the sdf along the axis is the distance to the bottom or the top
  EXPECT_NEAR(body->sdf(f.sphere_centre), -f.cylinder_height, 1e-12);
  for (double z = -0.39; z < 0.32; z += 0.01) {
    const Vector3d p(f.sphere_centre.x(), 0.0, z);
    const double depth =
        std::min(z - (f.sphere_centre.z() - f.radius), f.sphere_centre.z() + f.cylinder_height - z);
    EXPECT_NEAR(body->sdf(p), -depth, 1e-12) << "z = " << z;
  }
  // with the arm, the hinge end of the arm is solid
  f.arm_radius = 0.04;
  auto with_arm = float_body(f);
  EXPECT_LT(with_arm->sdf(f.hinge + Vector3d(0.05, 0, -0.04)), 0.0);
  EXPECT_GT(body->sdf(f.hinge + Vector3d(0.05, 0, -0.04)), 0.0);
}

TEST(Shapes, RotationAboutAHingeIsRigid) {
  FloatBody f;
  auto body = float_body(f);
  const Vector3d axis(0, -1, 0);  // θ > 0 lifts the float (it lies downstream of the hinge)
  auto lifted = rotated_about(body, f.hinge, axis, 0.2);
  const Lattice l = Lattice::centred(3, 0.025);
  const double v0 = filled_measure(*body, l), v1 = filled_measure(*lifted, l);
  EXPECT_NEAR(v1 / v0, 1.0, 0.01);
  // the bottom point moves up
  const Vector3d bottom = f.sphere_centre - Vector3d(0, 0, f.radius);
  const Vector3d moved = Eigen::AngleAxisd(0.2, axis) * (bottom - f.hinge) + f.hinge;
  EXPECT_GT(moved.z(), bottom.z());
  EXPECT_NEAR(lifted->sdf(moved + Vector3d(0, 0, -0.01)), 0.01, 1e-3);
}

TEST(Shapes, ShellUnionAndDifference) {
  const double dp = 0.01;
  const Lattice l = Lattice::centred(2, dp);
  // an open tank: outer box minus the inside (open at the top): 3 layers
  auto outer = box(Vector3d(-0.03, -1, -0.03), Vector3d(1.03, 1, 0.5));
  auto inner = box(Vector3d(0, -2, 0), Vector3d(1.0, 2, 1.0));
  auto tank = subtract(outer, inner);
  const std::size_t walls = fill_solid(*tank, l).size();
  EXPECT_EQ(walls, 106u * 53u - 100u * 50u);
  // shell of a thick box equals the box minus its core
  auto thick = box(Vector3d(0, -1, 0), Vector3d(0.5, 1, 0.4));
  EXPECT_EQ(fill_shell(*thick, l, 0.03).size(), 50u * 40u - 44u * 34u);
  // union of two overlapping boxes counts the overlap once
  auto u = unite({box(Vector3d(0, -1, 0), Vector3d(0.2, 1, 0.2)),
                  box(Vector3d(0.1, -1, 0.1), Vector3d(0.3, 1, 0.3))});
  EXPECT_EQ(fill_solid(*u, l).size(), 2u * 400u - 100u);
}

TEST(Shapes, FluidMinusSolids) {
  const double dp = 0.01;
  const Lattice l = Lattice::centred(2, dp);
  auto water = box(Vector3d(0, -1, 0), Vector3d(1.0, 1, 0.5));
  auto disc = sphere(Vector3d(0.5, 0, 0.25), 0.1);
  const auto fluid = fill_fluid(*water, {disc}, l);
  const auto solid = fill_solid(*disc, l);
  EXPECT_EQ(fluid.size() + solid.size(), 5000u);  // a partition of the block, no overlap
  for (const auto& p : fluid) EXPECT_GE(disc->sdf(p), 0.0);
  // clearance keeps a gap of at least that distance
  const auto apart = fill_fluid(*water, {disc}, l, 0.5 * dp);
  EXPECT_LT(apart.size(), fluid.size());
  for (const auto& p : apart) EXPECT_GE(disc->sdf(p), 0.5 * dp);
  EXPECT_EQ(boundary_layers(1.2 * std::sqrt(2.0) * dp, dp), 4);
  EXPECT_THROW(fill_solid(*half_space(Vector3d::Zero(), Vector3d::UnitZ()), l), ShapeError);
}

TEST(Shapes, ConvexPolygonLayersFollowTheSides) {
  // the Zhao wedge section: every particle of layer k lies (k + 1/2) dp inside the solid, the
  // particles of the lowest layer are evenly spaced along the sloped side (no lattice staircase),
  // and each layer holds about its length / dp particles
  WedgeSection w;
  w.keel = Vector2d(0.0, 0.02);
  w.deadrise = M_PI / 6;
  w.breadth = 0.5;
  w.side_height = 0.3;
  const double dp = 0.01;
  const auto shape = wedge(w);
  const auto points = convex_polygon_layers(w.outline(), dp, 3);
  std::size_t at_depth[3] = {0, 0, 0};
  for (const auto& q : points) {
    const double depth = -shape->sdf(Vector3d(q.x(), 0.0, q.y()));
    const double k = depth / dp - 0.5;
    ASSERT_NEAR(k, std::round(k), 1e-9) << q.transpose();
    ASSERT_GE(k, -1e-9);
    ASSERT_LE(k, 2.0 + 1e-9);
    ++at_depth[static_cast<int>(std::lround(k))];
  }
  const double perimeter = 2 * (0.25 / std::cos(w.deadrise)) + 2 * 0.3 + 0.5;
  EXPECT_NEAR(at_depth[0] * dp, perimeter, 5 * dp);
  EXPECT_GT(at_depth[0], at_depth[1]);  // the inner layers are shorter
  EXPECT_GT(at_depth[1], at_depth[2]);
  EXPECT_GT(at_depth[2] * dp, perimeter - 30 * dp);
  // spacing along the right-hand sloped side of the outer layer: equal, within 5% of dp
  std::vector<double> along;
  for (const auto& q : points)
    if (-shape->sdf(Vector3d(q.x(), 0.0, q.y())) < 0.6 * dp && q.x() > 0.02 && q.x() < 0.23 &&
        q.y() < w.keel.y() + 0.2)  // not the top side
      along.push_back(q.x() / std::cos(w.deadrise));
  std::sort(along.begin(), along.end());
  ASSERT_GT(along.size(), 10u);
  for (std::size_t i = 1; i < along.size(); ++i)
    EXPECT_NEAR(along[i] - along[i - 1], dp, 0.05 * dp);
  EXPECT_THROW(convex_polygon_layers({Vector2d(0, 0), Vector2d(0, 1), Vector2d(1, 0)}, dp, 1),
               ShapeError);                                              // clockwise
  EXPECT_THROW(convex_polygon_layers(w.outline(), 0.1, 3), ShapeError);  // thinner than 3 layers
}

TEST(Shapes, InsetMovesTheSurfaceInwards) {
  // sdf + depth: a sphere of r inset by d is the sphere of r − d, and so is its fill
  const double r = 0.2, d = 0.05, dp = 0.01;
  auto s = sphere(Vector3d(0.503, 0.0, 0.41), r);
  auto in = inset(s, d);
  for (const Vector3d& p :
       {Vector3d(0.503, 0.0, 0.41), Vector3d(0.7, 0.0, 0.41), Vector3d(0.9, 0.3, -0.1)})
    EXPECT_NEAR(in->sdf(p), s->sdf(p) + d, 1e-15);
  EXPECT_NEAR(filled_measure(*in, Lattice::centred(2, dp)) / (M_PI * (r - d) * (r - d)), 1.0, 0.01);
  EXPECT_EQ(inset(s, 0.0), s);
  EXPECT_THROW(inset(s, -0.1), ShapeError);
}

TEST(Shapes, SurfaceLayersFollowTheHullAtAboutDpSpacing) {
  // a sphere of radius 5 dp: layer k on the sphere of radius R - (k + 1/2) dp, points about dp
  // apart (never nearer than 0.9 dp), as many as the layer's area over dp^2, the same count
  // whatever the sphere's position against the fine lattice
  const double dp = 0.1, R = 0.5;
  const Vector3d c(0.013, -0.027, 0.041);
  const auto pts = fill_surface_layers(*sphere(c, R), 3, dp, 3);
  std::vector<std::vector<Vector3d>> layer(3);
  for (const auto& p : pts) {
    const double depth = R - (p - c).norm();
    const int k = static_cast<int>(std::lround(depth / dp - 0.5));
    ASSERT_GE(k, 0);
    ASSERT_LT(k, 3);
    EXPECT_NEAR(depth, (k + 0.5) * dp, 1e-3 * dp);
    layer[static_cast<std::size_t>(k)].push_back(p);
  }
  for (int k = 0; k < 3; ++k) {
    const auto& L = layer[static_cast<std::size_t>(k)];
    const double r = R - (k + 0.5) * dp;
    const double per_area = static_cast<double>(L.size()) * dp * dp / (4 * M_PI * r * r);
    EXPECT_GT(per_area, 0.8) << "layer " << k << ": " << L.size() << " points";
    EXPECT_LT(per_area, 1.25) << "layer " << k << ": " << L.size() << " points";
    double mean_nearest = 0.0;
    for (std::size_t i = 0; i < L.size(); ++i) {
      double nearest = 1e9;
      for (std::size_t j = 0; j < L.size(); ++j)
        if (j != i) nearest = std::min(nearest, (L[i] - L[j]).norm());
      EXPECT_GE(nearest, 0.9 * dp - 1e-12);
      mean_nearest += nearest / static_cast<double>(L.size());
    }
    EXPECT_LT(mean_nearest, 1.15 * dp) << "layer " << k;
  }
  const auto moved =
      fill_surface_layers(*sphere(c + Vector3d(0.0071, 0.0033, -0.0052), R), 3, dp, 3);
  EXPECT_NEAR(static_cast<double>(moved.size()) / static_cast<double>(pts.size()), 1.0, 0.05);
  // 2D: a circle's layers hold about their circumference over dp
  const auto ring = fill_surface_layers(*sphere(Vector3d(0.02, 0.0, -0.01), R), 2, dp, 1);
  for (const auto& p : ring) EXPECT_DOUBLE_EQ(p.y(), 0.0);
  EXPECT_NEAR(static_cast<double>(ring.size()) * dp / (2 * M_PI * (R - 0.5 * dp)), 1.0, 0.12);
  EXPECT_THROW(fill_surface_layers(*sphere(c, R), 3, 0.0, 1), ShapeError);
}
