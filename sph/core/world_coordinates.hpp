#pragma once
// A particle's coordinates as a world 3-vector and back: 3D stores (x, y, z), 2D stores (x, z)
// (bodies and their motions always work in 3D, sph/bodies/body_motion.hpp).
#include <Eigen/Core>

namespace wec::sph {

template <int Dim>
Eigen::Vector3d to_world(const double* x) {
  if constexpr (Dim == 2)
    return {x[0], 0.0, x[1]};
  else
    return {x[0], x[1], x[2]};
}

template <int Dim>
void from_world(const Eigen::Vector3d& w, double* x) {
  if constexpr (Dim == 2) {
    x[0] = w.x();
    x[1] = w.z();
  } else {
    for (int d = 0; d < 3; ++d) x[d] = w[d];
  }
}

}  // namespace wec::sph
