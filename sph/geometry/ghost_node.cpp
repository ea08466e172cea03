#include "sph/geometry/ghost_node.hpp"

#include <cmath>

namespace wec::geometry {

namespace {

// -2 f(p) grad f(p) for a signed distance f (|grad f| = 1 where it is defined).
template <class Sdf>
Eigen::Vector3d mirror_offset(Sdf&& f, const Eigen::Vector3d& p, int dim) {
  const double s = f(p);
  const Eigen::Vector3d g = sdf_gradient(f, p, dim);
  // two equally near surfaces cancel: no direction to mirror along
  if (g.norm() < 0.5) return Eigen::Vector3d::Zero();
  return -2.0 * s * g.normalized();
}

}  // namespace

Eigen::Vector3d ghost_offset(const Shape& solid, const Eigen::Vector3d& p, int dim) {
  return mirror_offset([&](const Eigen::Vector3d& x) { return solid.sdf(x); }, p, dim);
}

Eigen::Vector3d ghost_offset_into(const Shape& interior, const Eigen::Vector3d& p, int dim) {
  return mirror_offset([&](const Eigen::Vector3d& x) { return -interior.sdf(x); }, p, dim);
}

}  // namespace wec::geometry
