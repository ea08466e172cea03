#pragma once
// Submerged volume and centroid of any closed, outward-oriented triangulated surface below a
// horizontal plane z = η, by the divergence theorem: the solid below the plane is the union of
// tetrahedra (O, p0, p1, p2) over the clipped surface triangles, with the apex O on the plane, so
// the cut face (the water-plane lid) adds nothing and need not be built. 2D: the same with a
// closed counter-clockwise polygon in (x, z) and triangles (O, p0, p1).
// Used to check the exact float hydrostatics (rom/hydrostatics.hpp) and for shapes it cannot do.
#include <array>
#include <vector>

#include <Eigen/Dense>

#include "common/geometry/device_geometry.hpp"
#include "rom/hydrostatics.hpp"

namespace wec::rom {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
  TriangleMesh transformed(const geometry::DeviceGeometry& g, double theta) const;  // pose θ
  double volume() const;                                                            // enclosed
};

// The float of `g` at θ = 0 as an inscribed polyhedron: n_around segments around the axis,
// n_around/4 latitude bands on the hemisphere, one band on the cylinder, fans on the pole and top.
TriangleMesh float_mesh(const geometry::DeviceGeometry& g, int n_around);
Submerged clip_below(const TriangleMesh& mesh, double eta);

// 2D: closed polygon in (x, z) (y ignored), counter-clockwise.
using Polygon = std::vector<Eigen::Vector3d>;
Polygon float_polygon(const geometry::DeviceGeometry& g,
                      int n_arc);  // n_arc sides on the half-disc
Polygon transformed(const Polygon& p, const geometry::DeviceGeometry& g, double theta);
Submerged clip_below(const Polygon& polygon, double eta);  // area per metre, centroid

}  // namespace wec::rom
