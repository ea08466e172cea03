#pragma once
// Ghost nodes of modified dynamic boundary conditions (mDBC, English et al. 2021): each boundary
// particle's mirror image through the surface of the solid it belongs to, in the fluid. The
// boundary particle's density is extrapolated from the fluid around its ghost node
// (sph/core/mdbc.hpp), so the wall pushes back with the fluid's own pressure at the interface
// instead of one that its particles built up by compressing themselves.
#include <Eigen/Dense>

#include "sph/geometry/shapes.hpp"

namespace wec::geometry {

// Offset from a boundary particle at `p` (inside `solid`, sdf < 0) to its ghost node,
// -2 sdf(p) grad sdf(p): the mirror image through the nearest surface point, or through the
// nearest edge or corner where that is nearer (outside a box corner the ghost lies on the
// diagonal). `dim` 2 keeps the offset in the x-z plane. A point where the gradient is not
// defined (on a medial axis, e.g. the middle of a thin plate) gets a zero offset.
Eigen::Vector3d ghost_offset(const Shape& solid, const Eigen::Vector3d& p, int dim);

// The same for a particle outside the region `interior` (a tank wall around its water):
// the mirror image through the interior's surface, into the interior.
Eigen::Vector3d ghost_offset_into(const Shape& interior, const Eigen::Vector3d& p, int dim);

}  // namespace wec::geometry
