#pragma once
// Solid shapes for particle generation, described by signed distance functions (SDF): negative
// inside, zero on the surface, positive outside. Coordinates are 3D (x down the tank, y across,
// z up); a 2D scene uses the y = 0 slice, so a sphere becomes a disc and the hemisphere-cylinder
// float becomes the CylinderSection2D float (half-disc + rectangle).
// Primitives are exact SDFs; unions, intersections and differences combine them with min/max,
// which is exact outside a union and a lower bound of the depth inside (fine for layer filling).
#include <algorithm>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace wec::geometry {

class ShapeError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Axis-aligned bounding box.
struct Aabb {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  bool empty() const { return (hi.array() < lo.array()).any(); }
  Aabb merged(const Aabb& o) const;
  Aabb intersected(const Aabb& o) const;
  Aabb expanded(double margin) const;
};

class Shape {
 public:
  virtual ~Shape() = default;
  virtual double sdf(const Eigen::Vector3d& p) const = 0;
  virtual Aabb bounds() const = 0;  // contains every point with sdf <= 0
  bool contains(const Eigen::Vector3d& p) const { return sdf(p) < 0.0; }
};

using ShapePtr = std::shared_ptr<const Shape>;

// Primitives.
ShapePtr box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
ShapePtr sphere(const Eigen::Vector3d& centre, double radius);
// Finite cylinder with flat ends, axis from a to b.
ShapePtr cylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius);
// Half-space n·(p - point) <= 0 (n need not be unit). Unbounded: use only inside an intersection.
ShapePtr half_space(const Eigen::Vector3d& point, const Eigen::Vector3d& outward_normal);
// Simple polygon in the x-z plane (vertices as (x, z), either orientation) extruded over
// y in [y_lo, y_hi]; pass infinite bounds for a 2D-only shape.
ShapePtr polygon_prism(const std::vector<Eigen::Vector2d>& xz, double y_lo, double y_hi);

// Combinations.
ShapePtr unite(std::vector<ShapePtr> parts);
ShapePtr intersect(std::vector<ShapePtr> parts);
ShapePtr subtract(ShapePtr from, ShapePtr removed);
// The shape moved `depth` inwards along its surface normal (sdf + depth: exact for an exact sdf,
// a close bound where unions and differences meet at edges). Parts thinner than 2 depth vanish.
ShapePtr inset(ShapePtr shape, double depth);
// Rigid placement: points of the result are rotation * p + translation for p in `shape`.
ShapePtr transformed(ShapePtr shape, const Eigen::Matrix3d& rotation,
                     const Eigen::Vector3d& translation);
// Rotation by `angle` (right-handed) about the axis through `point` with direction `axis`.
ShapePtr rotated_about(ShapePtr shape, const Eigen::Vector3d& point, const Eigen::Vector3d& axis,
                       double angle);

// Central-difference gradient of `f` at `p` (not normalised: about unit length where the signed
// distance is smooth, shorter on a medial axis), with a step far below any dp and far above
// round-off at tank scales; `dim` 2 leaves the y component 0.
template <class Sdf>
Eigen::Vector3d sdf_gradient(Sdf&& f, const Eigen::Vector3d& p, int dim) {
  const double e = 1e-6 * std::max(1.0, p.cwiseAbs().maxCoeff());
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (int d = 0; d < 3; ++d) {
    if (dim == 2 && d == 1) continue;
    Eigen::Vector3d a = p, b = p;
    a[d] += e;
    b[d] -= e;
    g[d] = (f(a) - f(b)) / (2.0 * e);
  }
  return g;
}

// 2D wedge section (x-z plane), keel pointing down: keel at `keel`, deadrise angle `deadrise`
// (rad, from the horizontal), breadth `breadth` between the knuckles, then vertical sides of
// `side_height` above the knuckles (0: a plain triangle). Extruded over y in [y_lo, y_hi].
struct WedgeSection {
  Eigen::Vector2d keel{0.0, 0.0};
  double deadrise = 0.0;
  double breadth = 0.0;
  double side_height = 0.0;
  double area() const;  // of the section
  std::vector<Eigen::Vector2d> outline() const;
};
ShapePtr wedge(const WedgeSection& w, double y_lo = -std::numeric_limits<double>::infinity(),
               double y_hi = std::numeric_limits<double>::infinity());

// The pitching float at θ = 0: a lower hemisphere of radius R centred at `sphere_centre`, a
// vertical cylinder of radius R and height `cylinder_height` above the centre, and (optionally)
// an arm of radius `arm_radius` from `hinge` to the top centre of the cylinder.
// Same numbers as wec::geometry::DeviceGeometry (radius, cylinder_height, sphere_centre, hinge).
struct FloatBody {
  double radius = 0.5;
  double cylinder_height = 0.22;
  Eigen::Vector3d sphere_centre{5.0, 0.0, 0.1};
  Eigen::Vector3d hinge{3.402, 0.0, 1.694};
  double arm_radius = 0.0;   // 0: no arm
  double volume_3d() const;  // hemisphere + cylinder, without the arm
  double area_2d() const;    // y = 0 section: half disc + rectangle, without the arm
};
ShapePtr float_body(const FloatBody& f);

}  // namespace wec::geometry
