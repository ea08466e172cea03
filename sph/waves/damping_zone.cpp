#include "sph/waves/damping_zone.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wec::sph {

DampingZone::DampingZone(const DampingZoneSpec& spec) : spec_(spec) {
  const double n = spec.direction.norm();
  if (!(n > 0.0) || !std::isfinite(n))
    throw std::invalid_argument("damping zone: direction must be non-zero");
  if (!(spec.length > 0.0)) throw std::invalid_argument("damping zone: length must be positive");
  if (!(spec.max_rate >= 0.0) || !std::isfinite(spec.max_rate))
    throw std::invalid_argument("damping zone: damping rate must be finite and not negative");
  dir_ = spec.direction / n;
}

DampingZone DampingZone::far_end(double x_end, double length, double max_rate) {
  DampingZoneSpec s;
  s.start = Eigen::Vector3d(x_end - length, 0.0, 0.0);
  s.length = length;
  s.max_rate = max_rate;
  return DampingZone(s);
}

double DampingZone::ramp(const Eigen::Vector3d& x) const {
  return std::clamp(dir_.dot(x - spec_.start) / spec_.length, 0.0, 1.0);
}

double DampingZone::factor(const Eigen::Vector3d& x, double dt) const {
  const double s = ramp(x);
  return std::exp(-spec_.max_rate * s * s * dt);
}

void DampingZone::apply(int dim, std::span<const double> position, std::span<double> velocity,
                        std::span<const int> kind, double dt) const {
  if (dim != 2 && dim != 3) throw std::invalid_argument("damping zone: dimension must be 2 or 3");
  const std::size_t n = kind.size(), d = static_cast<std::size_t>(dim);
  if (position.size() != n * d || velocity.size() != n * d)
    throw std::invalid_argument("damping zone: position/velocity arrays do not match n×dim");
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] != 0) continue;
    const double* p = &position[i * d];
    const Eigen::Vector3d x =
        d == 3 ? Eigen::Vector3d(p[0], p[1], p[2]) : Eigen::Vector3d(p[0], 0.0, p[1]);
    const double s = ramp(x);
    if (s <= 0.0) continue;
    const double f = std::exp(-spec_.max_rate * s * s * dt);
    for (std::size_t k = 0; k < d; ++k) velocity[i * d + k] *= f;
  }
}

}  // namespace wec::sph
