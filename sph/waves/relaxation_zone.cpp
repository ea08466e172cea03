#include "sph/waves/relaxation_zone.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wec::sph {

RelaxationZone::RelaxationZone(const RelaxationZoneSpec& spec) : spec_(spec) {
  if (!(spec.x_end > spec.x_start))
    throw std::invalid_argument("relaxation zone: x_end must lie after x_start");
  if (!(spec.max_rate >= 0.0) || !std::isfinite(spec.max_rate))
    throw std::invalid_argument("relaxation zone: the rate must be finite and not negative");
  if (!(spec.wave.H > 0.0) || !(spec.wave.T > 0.0) || !(spec.wave.depth > 0.0) ||
      !std::isfinite(spec.wave.depth))
    throw std::invalid_argument("relaxation zone: H, T and a finite depth must be positive");
  omega_ = spec.wave.omega();
  k_ = spec.wave.k();
  amplitude_ = spec.wave.amplitude();
  sinh_kh_ = std::sinh(k_ * spec.wave.depth);
  ramp_ = Ramp{Ramp::Kind::Cosine, spec.ramp_time};
}

double RelaxationZone::ramp(double x) const {
  return std::clamp((spec_.x_end - x) / (spec_.x_end - spec_.x_start), 0.0, 1.0);
}

Velocity2 RelaxationZone::target(double x, double z, double t) const {
  const double r = ramp_.value(t) * amplitude_ * omega_ / sinh_kh_;
  const double zeta = std::min(z - spec_.z_still, 0.0) + spec_.wave.depth;  // height above bed
  const double phase = k_ * (x - spec_.x_ref) - omega_ * t;
  return {r * std::cosh(k_ * zeta) * std::cos(phase), r * std::sinh(k_ * zeta) * std::sin(phase)};
}

double RelaxationZone::target_elevation(double x, double t) const {
  return ramp_.value(t) * amplitude_ * std::cos(k_ * (x - spec_.x_ref) - omega_ * t);
}

void RelaxationZone::apply(int dim, std::span<const double> position, std::span<double> velocity,
                           std::span<const int> kind, double t, double dt) const {
  if (dim != 2 && dim != 3)
    throw std::invalid_argument("relaxation zone: dimension must be 2 or 3");
  const std::size_t n = kind.size(), d = static_cast<std::size_t>(dim);
  if (position.size() != n * d || velocity.size() != n * d)
    throw std::invalid_argument("relaxation zone: position/velocity arrays do not match n×dim");
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] != 0) continue;
    const double* p = &position[i * d];
    const double s = ramp(p[0]);
    if (s <= 0.0) continue;
    const double f = std::exp(-spec_.max_rate * s * s * dt);
    const Velocity2 vt = target(p[0], p[d - 1], t);
    double* v = &velocity[i * d];
    v[0] = vt.u + (v[0] - vt.u) * f;
    if (d == 3) v[1] *= f;
    v[d - 1] = vt.w + (v[d - 1] - vt.w) * f;
  }
}

}  // namespace wec::sph
