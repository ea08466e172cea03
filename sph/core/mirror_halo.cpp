#include "sph/core/mirror_halo.hpp"

#include <algorithm>

#include "sph/core/parallel.hpp"
#include "sph/core/particles.hpp"

namespace wec::sph {

MirrorHalo::MirrorHalo(double plane_y, const std::array<double, 3>& lower,
                       const std::array<double, 3>& upper, double cell)
    : y0_(plane_y), cells_(lower, upper, cell) {}

void MirrorHalo::build(const double* position, const int* kind, std::size_t n, double radius) {
  constexpr int kFluid = static_cast<int>(ParticleKind::fluid);
  // the sources: every particle nearer the plane than the radius, in slot order
  select_indices(
      n, [&](std::size_t i) { return position[i * 3 + 1] - y0_ < radius; }, source_);
  // their images, sorted by cell (a stable sort of the slot order: deterministic)
  const std::size_t m = source_.size();
  position_.resize(3 * m);
  const std::ptrdiff_t sm0 = static_cast<std::ptrdiff_t>(m);
#pragma omp parallel for schedule(static) if (sm0 > kParallelMin)
  for (std::ptrdiff_t k = 0; k < sm0; ++k) {
    const double* x = position + 3 * source_[k];
    position_[3 * k] = x[0];
    position_[3 * k + 1] = 2.0 * y0_ - x[1];
    position_[3 * k + 2] = x[2];
  }
  cells_.build(position_.data(), m, order_);
  std::vector<std::uint32_t> sorted(m);
  scratch_.resize(3 * m);
  const std::ptrdiff_t sm = static_cast<std::ptrdiff_t>(m);
#pragma omp parallel for schedule(static) if (sm > kParallelMin)
  for (std::ptrdiff_t k = 0; k < sm; ++k) {
    sorted[k] = source_[order_[k]];
    for (int d = 0; d < 3; ++d) scratch_[3 * k + d] = position_[3 * order_[k] + d];
  }
  source_.swap(sorted);
  position_.swap(scratch_);

  // each particle's images within the radius: only particles nearer the plane than the radius
  // can have any (an image is as far below the plane as its source is above it)
  const double r2max = radius * radius;
  const std::ptrdiff_t sn = static_cast<std::ptrdiff_t>(n);
  std::vector<std::size_t>& begin = list_.begin;
  begin.assign(n + 1, 0);
  list_.radius = radius;
  auto visit = [&](std::size_t i, auto&& take) {
    const double* xi = position + 3 * i;
    if (xi[1] - y0_ >= radius) return;
    const bool fluid_i = kind[i] == kFluid;
    cells_.for_each_candidate_run(cells_.cell_of(xi), [&](std::size_t b, std::size_t e) {
      for (std::size_t k = b; k < e; ++k) {
        double r2 = 0.0;
        for (int d = 0; d < 3; ++d) {
          const double dx = xi[d] - position_[3 * k + d];
          r2 += dx * dx;
        }
        if (r2 < r2max && (fluid_i || kind[source_[k]] == kFluid)) take(k);
      }
    });
  };
  // count, offsets, fill (two passes over the few particles near the plane: no per-thread
  // buffers, and the list is in slot order for any thread count)
#pragma omp parallel for schedule(static) if (sn > kParallelMin)
  for (std::ptrdiff_t si = 0; si < sn; ++si) {
    std::size_t count = 0;
    visit(static_cast<std::size_t>(si), [&](std::size_t) { ++count; });
    begin[si + 1] = count;
  }
  inclusive_scan_offsets(begin);
  list_.index.resize(begin[n]);
#pragma omp parallel for schedule(static) if (sn > kParallelMin)
  for (std::ptrdiff_t si = 0; si < sn; ++si) {
    std::size_t at = begin[si];
    visit(static_cast<std::size_t>(si),
          [&](std::size_t k) { list_.index[at++] = static_cast<std::uint32_t>(k); });
  }
}

void MirrorHalo::refresh(const PairInput& in) {
  const std::size_t m = source_.size();
  const bool variable = in.particle_mass != nullptr;
  velocity_.resize(3 * m);
  density_.resize(m);
  pressure_.resize(m);
  inv_density_.resize(m);
  sound_.resize(m);
  kind_.resize(m);
  mass_.resize(variable ? m : 0);
  smoothing_.resize(variable ? m : 0);
  const std::ptrdiff_t sm = static_cast<std::ptrdiff_t>(m);
#pragma omp parallel for schedule(static) if (sm > kParallelMin)
  for (std::ptrdiff_t k = 0; k < sm; ++k) {
    const std::size_t s = source_[k];
    position_[3 * k] = in.position[3 * s];
    position_[3 * k + 1] = 2.0 * y0_ - in.position[3 * s + 1];
    position_[3 * k + 2] = in.position[3 * s + 2];
    velocity_[3 * k] = in.velocity[3 * s];
    velocity_[3 * k + 1] = -in.velocity[3 * s + 1];
    velocity_[3 * k + 2] = in.velocity[3 * s + 2];
    density_[k] = in.density[s];
    pressure_[k] = in.pressure[s];
    inv_density_[k] = in.inv_density[s];
    sound_[k] = in.sound_speed[s];
    kind_[k] = in.kind[s];
    if (variable) {
      mass_[k] = in.particle_mass[s];
      smoothing_[k] = in.smoothing_length[s];
    }
  }
  halo_.list = &list_;
  PairInput& f = halo_.fields;
  f = in;
  f.n = m;
  f.position = position_.data();
  f.velocity = velocity_.data();
  f.density = density_.data();
  f.pressure = pressure_.data();
  f.inv_density = inv_density_.data();
  f.sound_speed = sound_.data();
  f.kind = kind_.data();
  f.particle_mass = variable ? mass_.data() : nullptr;
  f.smoothing_length = variable ? smoothing_.data() : nullptr;
}

}  // namespace wec::sph
