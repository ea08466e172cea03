#pragma once
// Particle generation on the dp lattice: lattice points origin + i·dp (i integer; in 2D only x
// and z vary, y = origin.y). With the default origin dp/2 a box whose faces lie on multiples of
// dp holds exactly (L/dp)^dim points, so volume = N dp^dim. Points inside a shape are those with
// sdf < 0; a boundary (DBC) fill keeps only the points within `thickness` of the surface.
#include <vector>

#include <Eigen/Dense>

#include "sph/geometry/shapes.hpp"

namespace wec::geometry {

struct Lattice {
  int dim = 2;  // 2: (x, z) at y = origin.y; 3: (x, y, z)
  double dp = 0.01;
  Eigen::Vector3d origin = Eigen::Vector3d::Constant(0.005);
  static Lattice centred(int dim, double dp);  // origin dp/2 in every direction (y = 0 in 2D)
  double cell_volume() const;                  // dp^dim
};

// Every lattice point inside `shape`.
std::vector<Eigen::Vector3d> fill_solid(const Shape& shape, const Lattice& lattice);

// Lattice points inside `shape` no deeper than `thickness` below its surface (sdf in
// (-thickness, 0)): the layers of boundary particles that dynamic boundary conditions need.
std::vector<Eigen::Vector3d> fill_shell(const Shape& shape, const Lattice& lattice,
                                        double thickness);

// Lattice points inside `region` whose distance from every solid is at least `clearance`
// (sdf >= clearance): fluid regions minus solids. clearance 0 on the solids' own lattice leaves
// no gap and no overlap.
std::vector<Eigen::Vector3d> fill_fluid(const Shape& region, const std::vector<ShapePtr>& solids,
                                        const Lattice& lattice, double clearance = 0.0);

// Boundary particles that follow the sides of a convex polygon (2D, counter-clockwise `outline`
// in (x, z)) instead of the lattice's staircase: layer k = 0..layers-1 lies on the outline moved
// inwards by (k + 1/2) dp, each side of it cut into round(length/dp) equal pieces with a particle
// at the middle of each. A sloped side on the lattice is a staircase of flat steps, each of which
// slams into the water on its own (docs/VALIDATION.md, wedge drop); these layers keep the slope.
// Throws if the outline is not convex and counter-clockwise or is too thin for the layers.
std::vector<Eigen::Vector2d> convex_polygon_layers(const std::vector<Eigen::Vector2d>& outline,
                                                   double dp, int layers);

// Boundary particles on the shape's inner offset surfaces instead of the lattice: layer
// k = 0..layers-1 is the level set sdf = -(k + 1/2) dp (as `convex_polygon_layers`), sampled at a
// spacing of about dp (no two points closer than 0.9 dp). A curved hull on the lattice is a few
// protruding corners at coarse dp (the 3D float at dp = R/2.5 is a dozen particles); these
// layers keep its shape. Points: candidates of a dp/5 lattice near each level set, moved onto it
// along the sdf gradient, then kept greedily in lattice order. Deterministic; dim 2 samples the
// (x, z) plane at y = 0. Stops early when a level set is empty (the body is thinner).
std::vector<Eigen::Vector3d> fill_surface_layers(const Shape& shape, int dim, double dp,
                                                 int layers);

// Number of boundary layers a DBC wall needs so that the kernel support 2h is covered.
int boundary_layers(double h, double dp);

}  // namespace wec::geometry
