#include "sph/core/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "sph/core/mdbc.hpp"
#include "sph/core/neighbour_list.hpp"
#include "sph/core/parallel.hpp"
#include "sph/core/world_coordinates.hpp"

namespace wec::sph {

double SolverSettings::mass() const {
  return eos.rho0 * std::pow(dp, dim);
}

namespace {

template <class T>
void permute(std::vector<T>& field, const std::vector<std::size_t>& order, int stride,
             std::vector<T>& scratch) {
  scratch.resize(field.size());
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(order.size());
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::ptrdiff_t k = 0; k < n; ++k)
    for (int d = 0; d < stride; ++d) scratch[k * stride + d] = field[order[k] * stride + d];
  field.swap(scratch);
}

// Adds the wall time since the previous lap to a phase's total.
class PhaseClock {
 public:
  void lap(double& total) {
    const auto now = std::chrono::steady_clock::now();
    total += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// to = from, the copy split over the threads (a step copies its state three times)
void parallel_copy(const std::vector<double>& from, std::vector<double>& to) {
  to.resize(from.size());
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(from.size());
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::ptrdiff_t k = 0; k < n; ++k) to[k] = from[k];
}

template <int Dim>
std::array<double, Dim> head(const std::array<double, 3>& a) {
  std::array<double, Dim> out{};
  for (int d = 0; d < Dim; ++d) out[d] = a[d];
  return out;
}

}  // namespace

Simulation::Simulation(SolverSettings settings, Particles particles, std::vector<Body> bodies,
                       std::vector<std::unique_ptr<ParticleEffect>> effects,
                       std::vector<double> ghost_offset)
    : settings_(std::move(settings)),
      p_(std::move(particles)),
      effects_(std::move(effects)),
      ghost_offset_(std::move(ghost_offset)) {
  const int dim = settings_.dim;
  if (dim != 2 && dim != 3) throw std::invalid_argument("Simulation: dim must be 2 or 3");
  if (p_.dim != dim) throw std::invalid_argument("Simulation: particles have the wrong dim");
  if (!(settings_.h > 0.0) || !(settings_.dp > 0.0) || !(settings_.eos.c0 > 0.0))
    throw std::invalid_argument("Simulation: h, dp and c0 must be positive");
  check_resolution();
  // ids 0..n-1, each once: the per-id arrays (ghost offsets, body reference positions, a
  // restore's levels) are indexed by them
  try {
    slots_.rebuild(p_.id.data(), p_.size());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("Simulation: {}", e.what()));
  }
  if (slots_.id_bound() != p_.size())
    throw std::invalid_argument(
        fmt::format("Simulation: particle ids must be 0 to {} (each once); the largest is {}",
                    p_.size() - 1, slots_.id_bound() - 1));
  coupling_ = BodyCoupling(std::move(bodies), p_, body_particle_masses(p_), settings_.symmetry_y);
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.is_fluid(i)) ++fluid_count_;
  if (mdbc() && ghost_offset_.size() != 3 * p_.size())
    throw std::invalid_argument(
        fmt::format("Simulation: mdbc needs 3 ghost offset components per particle ({}), got {}",
                    3 * p_.size(), ghost_offset_.size()));
  if (!mdbc()) ghost_offset_.clear();
  if (settings_.symmetry_y) {
    if (dim != 3) throw std::invalid_argument("Simulation: a symmetry plane needs dim = 3");
    if (mdbc())
      throw std::invalid_argument(
          "Simulation: a symmetry plane works with DBC boundaries only (mDBC ghost nodes near the "
          "plane would miss the mirrored fluid)");
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (!(p_.position[i * 3 + 1] > *settings_.symmetry_y))
        throw std::invalid_argument(fmt::format(
            "Simulation: particle {} at y = {:.6g} m is not above the symmetry plane y = {:.6g} m",
            i, p_.position[i * 3 + 1], *settings_.symmetry_y));
  }

  // the cell grid: cells of the neighbour-list radius (kernel support 2h plus the skin; variable
  // resolution: of the finest level, the coarser ones scanning more rings of cells)
  const double cell = 2.0 * settings_.resolution().finest_smoothing_length() + skin();
  // the images' grid: of the largest radius
  const double image_cell = list_radius();
  if (dim == 2) {
    cells2_ = CellList<2>(head<2>(settings_.grid_lower), head<2>(settings_.grid_upper), cell);
    loop2_ = select_pair_loop<2>(settings_.model, variable());
  } else {
    cells3_ = CellList<3>(head<3>(settings_.grid_lower), head<3>(settings_.grid_upper), cell);
    loop3_ = select_pair_loop<3>(settings_.model, variable());
    if (settings_.symmetry_y) {
      // the images' grid: the band of two cells either side of the plane
      auto lower = settings_.grid_lower, upper = settings_.grid_upper;
      lower[1] = *settings_.symmetry_y - 2.0 * image_cell;
      upper[1] = *settings_.symmetry_y + 2.0 * image_cell;
      halo_ = MirrorHalo(*settings_.symmetry_y, lower, upper, image_cell);
    }
  }
}

void Simulation::check_resolution() {
  const Resolution res = settings_.resolution();
  if (settings_.levels < 1 || settings_.levels > kMaxResolutionLevels)
    throw std::invalid_argument(fmt::format("Simulation: {} resolution levels (1 to {} allowed)",
                                            settings_.levels, kMaxResolutionLevels));
  if (p_.level.size() != p_.size() || p_.smoothing_length.size() != p_.size())
    throw std::invalid_argument(
        "Simulation: every particle needs a resolution level and a smoothing length");
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const int l = p_.level[i];
    if (l < 0 || l >= settings_.levels)
      throw std::invalid_argument(
          fmt::format("Simulation: particle {} has resolution level {}, outside 0..{}", i, l,
                      settings_.levels - 1));
    double& h = p_.smoothing_length[i];
    if (!variable() || !(h > 0.0)) h = res.smoothing_length(l);
    // graded: between its level's h and the next coarser level's
    if (!(h >= res.smoothing_length(l)) || !(h <= res.smoothing_length(std::max(l - 1, 0))))
      throw std::invalid_argument(fmt::format(
          "Simulation: particle {} of level {} has smoothing length {} m, outside its level's "
          "{} to {} m",
          i, l, h, res.smoothing_length(l), res.smoothing_length(std::max(l - 1, 0))));
  }
  if (variable() && mdbc())
    throw std::invalid_argument(
        "Simulation: variable resolution works with DBC boundaries only (the mDBC ghost-node "
        "extrapolation assumes one particle spacing)");
  // by id (creation order), for a restore
  if (variable()) smoothing_by_id_ = p_.smoothing_length;
  if (variable()) level_by_id_ = p_.level;
}

std::vector<double> Simulation::body_particle_masses(const Particles& p) const {
  // a body is made at one level (the scene builder's zones): its particles share one mass
  const Resolution res = settings_.resolution();
  std::vector<double> mass;
  std::vector<int> level;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] < 0) continue;
    const std::size_t b = static_cast<std::size_t>(p.body[i]);
    if (level.size() <= b) level.resize(b + 1, -1);
    if (level[b] >= 0 && level[b] != p.level[i])
      throw std::invalid_argument(fmt::format(
          "Simulation: body {} has particles of resolution levels {} and {}: a body is made at "
          "one spacing",
          b, level[b], p.level[i]));
    level[b] = p.level[i];
  }
  for (int l : level) mass.push_back(res.mass(std::max(l, 0)));
  return mass;
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

std::vector<double> Simulation::pressures() const {
  std::vector<double> p(p_.size());
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = settings_.eos.pressure(p_.density[i]);
  return p;
}

void Simulation::step() {
  if (settings_.dim == 2)
    step_impl<2>();
  else
    step_impl<3>();
}

template <int Dim>
void Simulation::sort_by_cell(bool with_saved_state) {
  CellList<Dim>& cells = [this]() -> CellList<Dim>& {
    if constexpr (Dim == 2)
      return cells2_;
    else
      return cells3_;
  }();
  cells.build(p_.position.data(), p_.size(), order_);
  permute(p_.position, order_, Dim, scratch_real_);
  permute(p_.velocity, order_, Dim, scratch_real_);
  permute(p_.density, order_, 1, scratch_real_);
  permute(p_.kind, order_, 1, scratch_int_);
  permute(p_.body, order_, 1, scratch_int_);
  permute(p_.id, order_, 1, scratch_int64_);
  slots_.rebuild(p_.id.data(), p_.size());
  if (variable()) {
    // (uniform: every level 0 and every h the scene's, nothing to reorder)
    permute(p_.level, order_, 1, scratch_int_);
    permute(p_.smoothing_length, order_, 1, scratch_real_);
    // each particle's mass, in slot order, for the pair loop
    const auto m = settings_.resolution().masses();
    particle_mass_.resize(p_.size());
    for (std::size_t k = 0; k < p_.size(); ++k) particle_mass_[k] = m[p_.level[k]];
  }
  if (with_saved_state) {
    permute(position_n_, order_, Dim, scratch_real_);
    permute(velocity_n_, order_, Dim, scratch_real_);
    permute(density_n_, order_, 1, scratch_real_);
  }
  // the neighbour list on the sorted positions
  const std::size_t n = p_.size();
  fluid_prefix_.resize(n + 1);
  fluid_prefix_[0] = 0;
  const std::ptrdiff_t sn = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (sn > kParallelMin)
  for (std::ptrdiff_t k = 0; k < sn; ++k)
    fluid_prefix_[k + 1] = p_.kind[k] == static_cast<int>(ParticleKind::fluid);
  inclusive_scan_offsets(fluid_prefix_);
  coupling_.index(p_);
  if (variable())
    build_variable_neighbour_list<Dim>(cells, p_.position.data(), p_.kind.data(),
                                       p_.smoothing_length.data(), fluid_prefix_.data(), n, skin(),
                                       neighbours_);
  else
    build_neighbour_list<Dim>(cells, p_.position.data(), p_.kind.data(), fluid_prefix_.data(), n,
                              list_radius(), neighbours_);
  if constexpr (Dim == 3)
    if (settings_.symmetry_y) halo_.build(p_.position.data(), p_.kind.data(), n, list_radius());
  parallel_copy(p_.position, list_position_);
  if (mdbc()) {
    place_ghosts<Dim>();
    build_ghost_list<Dim>(cells, p_.position.data(), p_.kind.data(), ghost_.data(), n,
                          2.0 * settings_.h + skin(), ghost_list_);
    parallel_copy(ghost_, ghost_list_position_);
  }
  ++list_builds_;
}

template <int Dim>
void Simulation::place_ghosts() {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p_.size());
  ghost_.resize(p_.position.size());
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (p_.kind[i] == static_cast<int>(ParticleKind::fluid)) continue;
    const Eigen::Vector3d off0(&ghost_offset_[3 * p_.id[i]]);
    const int b = p_.body[i];
    const Eigen::Vector3d off = b >= 0 ? Eigen::Vector3d(coupling_.rotation(b) * off0) : off0;
    double o[Dim];
    from_world<Dim>(off, o);
    for (int d = 0; d < Dim; ++d) ghost_[i * Dim + d] = p_.position[i * Dim + d] + o[d];
  }
}

template <int Dim>
bool Simulation::list_still_covers() const {
  // a pair comes closer by at most twice the largest displacement since the build, so the list
  // (radius 2h + skin) still holds every pair within 2h while that displacement is below skin/2
  // (mdbc: the ghost nodes, whose fluid list has the same radius, count as particles)
  if (list_position_.size() != p_.position.size()) return false;
  if (mdbc() && ghost_list_position_.size() != p_.position.size()) return false;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p_.size());
  const bool ghosts = mdbc();
  double moved2 = 0.0;
#pragma omp parallel for schedule(static) if (n > kParallelMin) reduction(max : moved2)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    double r2 = 0.0, g2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      const double dx = p_.position[i * Dim + d] - list_position_[i * Dim + d];
      r2 += dx * dx;
    }
    if (ghosts && p_.kind[i] != static_cast<int>(ParticleKind::fluid))
      for (int d = 0; d < Dim; ++d) {
        const double dg = ghost_[i * Dim + d] - ghost_list_position_[i * Dim + d];
        g2 += dg * dg;
      }
    moved2 = std::max({moved2, r2, g2});
  }
  return 4.0 * moved2 < skin() * skin();
}

PairInput Simulation::pair_input() const {
  const TaitEos eos = settings_.eos;
  PairInput in;
  in.n = p_.size();
  in.position = p_.position.data();
  in.velocity = p_.velocity.data();
  in.density = p_.density.data();
  in.pressure = pressure_.data();
  in.inv_density = inv_density_.data();
  in.sound_speed = sound_.data();
  in.kind = p_.kind.data();
  if (variable()) {
    in.particle_mass = particle_mass_.data();
    in.smoothing_length = p_.smoothing_length.data();
  }
  in.mass = settings_.mass();
  in.h = settings_.h;
  in.c0 = eos.c0;
  in.rho0 = eos.rho0;
  in.eos_b = eos.b();
  in.eos_gamma = eos.gamma;
  in.gravity = settings_.gravity;
  return in;
}

template <int Dim>
void Simulation::compute_rates() {
  const std::size_t n = p_.size();
  pressure_.resize(n);
  sound_.resize(n);
  inv_density_.resize(n);
  density_rate_.resize(n);
  acceleration_.resize(n * Dim);
  viscous_rate_.resize(n);
  const TaitEos eos = settings_.eos;
  const std::ptrdiff_t sn = static_cast<std::ptrdiff_t>(n);
  if (mdbc()) {
    MdbcInput g;
    g.n = n;
    g.position = p_.position.data();
    g.ghost = ghost_.data();
    g.kind = p_.kind.data();
    g.mass = settings_.mass();
    g.h = settings_.h;
    g.rho0 = eos.rho0;
    mdbc_boundary_density<Dim>(ghost_list_, g, p_.density.data());
  }
#pragma omp parallel for schedule(static) if (sn > kParallelMin)
  for (std::ptrdiff_t i = 0; i < sn; ++i) {
    pressure_[i] = eos.pressure(p_.density[i]);
    sound_[i] = eos.sound_speed(p_.density[i]);
    inv_density_[i] = 1.0 / p_.density[i];
  }
  const PairInput in = pair_input();
  PairOutput out{density_rate_.data(), acceleration_.data(), viscous_rate_.data()};
  const PairHalo* halo = nullptr;
  if (settings_.symmetry_y) {
    halo_.refresh(in);
    halo = &halo_.pair_halo();
  }
  if constexpr (Dim == 2)
    loop2_(neighbours_, in, settings_.model, pair_scratch_, out, halo);
  else
    loop3_(neighbours_, in, settings_.model, pair_scratch_, out, halo);
  if (mdbc()) {
    // boundary densities come from the fluid at every evaluation, not from their rate
#pragma omp parallel for schedule(static) if (sn > kParallelMin)
    for (std::ptrdiff_t i = 0; i < sn; ++i)
      if (p_.kind[i] != static_cast<int>(ParticleKind::fluid)) density_rate_[i] = 0.0;
  }
}

template <int Dim>
void Simulation::compute_shift(double dt) {
  // from the fields of the corrector's evaluation (positions at t_n + dt/2), on its list and,
  // with a symmetry plane, its images
  shift_.resize(p_.size() * Dim);
  const PairHalo* halo = settings_.symmetry_y ? &halo_.pair_halo() : nullptr;
  shifting_displacement<Dim>(neighbours_, pair_input(), halo, settings_.shifting, dt,
                             settings_.dp / settings_.h, shifting_scratch_, shift_.data());
}

template <int Dim>
void Simulation::apply_shift() {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p_.size());
  const bool plane = settings_.symmetry_y.has_value();
  const double y0 = plane ? *settings_.symmetry_y : 0.0;
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (p_.kind[i] != static_cast<int>(ParticleKind::fluid)) continue;
    double* s = &shift_[i * Dim];
    // a shift never takes a particle through the symmetry plane
    if (Dim == 3 && plane && !(p_.position[i * Dim + 1] + s[1] > y0)) s[1] = 0.0;
    for (int d = 0; d < Dim; ++d) p_.position[i * Dim + d] += s[d];
  }
}

template <int Dim>
double Simulation::time_step() const {
  // dt = CFL min(min_i sqrt(h/|a_i|), h/(max(c0, 10|v|max) + max_i visc_i)), floored
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p_.size());
  double a2max = 0.0, v2max = 0.0, visc = 0.0;
  const auto& g = settings_.gravity;
#pragma omp parallel for schedule(static) if (n > kParallelMin) reduction(max : a2max, v2max, visc)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    visc = std::max(visc, viscous_rate_[i]);
    if (p_.kind[i] != static_cast<int>(ParticleKind::fluid)) continue;
    double a2 = 0.0, v2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      const double a = acceleration_[i * Dim + d] + g[d];
      a2 += a * a;
      v2 += p_.velocity[i * Dim + d] * p_.velocity[i * Dim + d];
    }
    a2max = std::max(a2max, a2);
    v2max = std::max(v2max, v2);
  }
  if (variable()) return variable_time_step<Dim>();
  const double h = settings_.h;
  const double amax = std::sqrt(a2max);
  const double dt_force =
      amax > 0.0 ? std::sqrt(h / amax) : std::numeric_limits<double>::infinity();
  const double cs = std::max(settings_.eos.c0, 10.0 * std::sqrt(v2max));
  const double dt_cv = h / (cs + visc);
  const double dt = settings_.cfl * std::min(dt_force, dt_cv);
  return std::max(dt, settings_.dt_floor_factor * h / settings_.eos.c0);
}

template <int Dim>
double Simulation::variable_time_step() const {
  // the same criteria with each particle's own h: min_i sqrt(h_i/|a_i|) and
  // min_i h_i/(max(c0, 10|v|max) + visc_i)
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p_.size());
  const auto& g = settings_.gravity;
  double v2max = 0.0;
#pragma omp parallel for schedule(static) if (n > kParallelMin) reduction(max : v2max)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    if (p_.kind[i] != static_cast<int>(ParticleKind::fluid)) continue;
    double v2 = 0.0;
    for (int d = 0; d < Dim; ++d) v2 += p_.velocity[i * Dim + d] * p_.velocity[i * Dim + d];
    v2max = std::max(v2max, v2);
  }
  const double cs = std::max(settings_.eos.c0, 10.0 * std::sqrt(v2max));
  double dt_force2 = std::numeric_limits<double>::infinity();  // min h/|a|
  double dt_cv = std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) if (n > kParallelMin) reduction(min : dt_force2, dt_cv)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double h = p_.smoothing_length[i];
    dt_cv = std::min(dt_cv, h / (cs + viscous_rate_[i]));
    if (p_.kind[i] != static_cast<int>(ParticleKind::fluid)) continue;
    double a2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
      const double a = acceleration_[i * Dim + d] + g[d];
      a2 += a * a;
    }
    if (a2 > 0.0) dt_force2 = std::min(dt_force2, h / std::sqrt(a2));
  }
  const double dt = settings_.cfl * std::min(std::sqrt(dt_force2), dt_cv);
  const double h_min = settings_.resolution().finest_smoothing_length();
  return std::max(dt, settings_.dt_floor_factor * h_min / settings_.eos.c0);
}

template <int Dim>
void Simulation::step_impl() {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p_.size());
  const auto g = settings_.gravity;
  const double rho0 = settings_.eos.rho0;
  constexpr int kFluid = static_cast<int>(ParticleKind::fluid);
  PhaseClock clock;

  // predictor: rates at t_n, then half a step (on the list of an earlier step while it covers)
  if (mdbc()) place_ghosts<Dim>();
  const bool covers_n = list_still_covers<Dim>();
  clock.lap(times_.integrate);
  if (!covers_n) sort_by_cell<Dim>(false);
  clock.lap(times_.neighbours);
  compute_rates<Dim>();
  clock.lap(times_.rates);
  const double dt = time_step<Dim>();
  const double half = 0.5 * dt;
  parallel_copy(p_.position, position_n_);
  parallel_copy(p_.velocity, velocity_n_);
  parallel_copy(p_.density, density_n_);
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double rho = p_.density[i] + half * density_rate_[i];
    if (p_.kind[i] == kFluid) {
      for (int d = 0; d < Dim; ++d) {
        const std::size_t k = i * Dim + d;
        p_.position[k] += half * p_.velocity[k];
        p_.velocity[k] += half * (acceleration_[k] + g[d]);
      }
      p_.density[i] = rho;
    } else {
      p_.density[i] = std::max(rho, rho0);  // walls never pull fluid
    }
  }
  clock.lap(times_.integrate);
  coupling_.advance<Dim>(Stage::predictor, time_, dt, acceleration_.data(), p_);
  clock.lap(times_.bodies);
  for (auto& e : effects_) e->after_update(Stage::predictor, time_, dt, p_);
  clock.lap(times_.effects);

  // corrector: rates at t_n + dt/2, full step from t_n
  if (mdbc()) place_ghosts<Dim>();
  const bool covers_half = list_still_covers<Dim>();
  clock.lap(times_.integrate);
  if (!covers_half) sort_by_cell<Dim>(true);
  clock.lap(times_.neighbours);
  compute_rates<Dim>();
  clock.lap(times_.rates);
  const bool shifting = settings_.shifting.enabled();
  if (shifting) compute_shift<Dim>(dt);
  clock.lap(times_.effects);
  bool finite = true;
  const bool plane = Dim == 3 && settings_.symmetry_y.has_value();
  const double y0 = plane ? *settings_.symmetry_y : 0.0;
  long long crossed = 0;
#pragma omp parallel for schedule(static) if (n > kParallelMin) reduction(&& : finite) \
    reduction(+ : crossed)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    // DualSPHysics density update: rho^{n+1} = rho^n (2 - eps)/(2 + eps)
    const double eps = -density_rate_[i] * dt / p_.density[i];
    const double rho = density_n_[i] * (2.0 - eps) / (2.0 + eps);
    if (p_.kind[i] == kFluid) {
      for (int d = 0; d < Dim; ++d) {
        const std::size_t k = i * Dim + d;
        const double v = velocity_n_[k] + dt * (acceleration_[k] + g[d]);
        p_.position[k] = position_n_[k] + half * (v + velocity_n_[k]);
        p_.velocity[k] = v;
        finite = finite && std::isfinite(p_.position[k]);
      }
      // A step that takes a fluid particle through the symmetry plane: in the whole symmetric
      // domain its mirror twin crosses the other way at the same moment, so the half keeps the
      // twin, the particle reflected (position and normal velocity). The images alone cannot
      // stop it: a particle on the plane coincides with its image, where the kernel gradient
      // and so their repulsion vanish; once below, its image and the water above push it on
      // out of the domain (measured: laminar forced runs at dp 0.14 m lost 35 particles so).
      if (plane && p_.position[i * Dim + 1] < y0) {
        p_.position[i * Dim + 1] = 2.0 * y0 - p_.position[i * Dim + 1];
        p_.velocity[i * Dim + 1] = -p_.velocity[i * Dim + 1];
        ++crossed;
      }
      p_.density[i] = rho;
      finite = finite && std::isfinite(rho);
    } else {
      p_.density[i] = std::max(rho, rho0);
    }
  }
  if (shifting) apply_shift<Dim>();
  clock.lap(times_.integrate);
  coupling_.advance<Dim>(Stage::corrector, time_, dt, acceleration_.data(), p_);
  clock.lap(times_.bodies);
  for (auto& e : effects_) e->after_update(Stage::corrector, time_, dt, p_);
  clock.lap(times_.effects);

  plane_crossings_ += crossed;
  time_ += dt;
  last_dt_ = dt;
  ++step_;
  if (!finite)
    throw SimulationError(fmt::format(
        "simulation diverged: non-finite fluid position or density at t = {:.6g} s (step {})",
        time_, step_));
}

SimulationState Simulation::save() const {
  SimulationState s;
  s.time = time_;
  s.step = step_;
  s.reals["position"] = p_.position;
  s.reals["velocity"] = p_.velocity;
  s.reals["density"] = p_.density;
  s.reals["last_dt"] = {last_dt_};
  // the run goes on with the list it had, so a resumed run repeats the uninterrupted one exactly
  if (!list_position_.empty()) s.reals["list_position"] = list_position_;
  if (!ghost_list_position_.empty()) s.reals["ghost_list_position"] = ghost_list_position_;
  s.integers["kind"].assign(p_.kind.begin(), p_.kind.end());
  s.integers["body"].assign(p_.body.begin(), p_.body.end());
  s.integers["id"].assign(p_.id.begin(), p_.id.end());
  // stateless bodies and effects store nothing (an absent entry restores as empty)
  for (auto& [name, st] : coupling_.states())
    if (!st.empty()) s.reals["body." + name] = std::move(st);
  for (std::size_t e = 0; e < effects_.size(); ++e)
    if (auto st = effects_[e]->state(); !st.empty())
      s.reals[fmt::format("effect.{}.{}", e, effects_[e]->name())] = std::move(st);
  return s;
}

void Simulation::restore(const SimulationState& s) {
  auto reals = [&](const std::string& k) -> const std::vector<double>& {
    auto it = s.reals.find(k);
    if (it == s.reals.end()) throw SimulationError("checkpoint lacks '" + k + "'");
    return it->second;
  };
  auto ints = [&](const std::string& k) -> const std::vector<long long>& {
    auto it = s.integers.find(k);
    if (it == s.integers.end()) throw SimulationError("checkpoint lacks '" + k + "'");
    return it->second;
  };
  const std::size_t n = p_.size();
  if (reals("position").size() != n * p_.dim || ints("id").size() != n)
    throw SimulationError(fmt::format(
        "checkpoint does not match the scene: {} particles in the checkpoint, {} in the scene",
        ints("id").size(), n));
  p_.position = reals("position");
  p_.velocity = reals("velocity");
  p_.density = reals("density");
  const auto& kind = ints("kind");
  const auto& body = ints("body");
  const auto& id = ints("id");
  for (std::size_t i = 0; i < n; ++i) {
    p_.kind[i] = static_cast<int>(kind[i]);
    p_.body[i] = static_cast<int>(body[i]);
    p_.id[i] = static_cast<std::int64_t>(id[i]);
    if (id[i] < 0 || static_cast<std::size_t>(id[i]) >= n)
      throw SimulationError("checkpoint has a particle id outside the scene's");
    // a particle keeps the level and h it was made with (by id)
    if (variable()) {
      p_.level[i] = level_by_id_[id[i]];
      p_.smoothing_length[i] = smoothing_by_id_[id[i]];
    }
  }
  try {
    slots_.rebuild(p_.id.data(), n);  // a repeated id is a broken checkpoint
  } catch (const std::invalid_argument& e) {
    throw SimulationError(fmt::format("checkpoint: {}", e.what()));
  }
  last_dt_ = reals("last_dt").at(0);
  list_position_.clear();
  ghost_list_position_.clear();
  if (auto it = s.reals.find("list_position");
      it != s.reals.end() && it->second.size() == p_.position.size()) {
    // rebuild the saved run's list from the positions it was built on; the particles are still
    // in that build's cell order, so the stable sort leaves them (order_ is the identity)
    std::vector<double> current = std::move(p_.position);
    p_.position = it->second;
    if (p_.dim == 2)
      sort_by_cell<2>(false);
    else
      sort_by_cell<3>(false);
    // mdbc: the ghost list from the ghost nodes it was built on (the body poses of that build)
    if (auto g = s.reals.find("ghost_list_position");
        mdbc() && g != s.reals.end() && g->second.size() == p_.position.size()) {
      ghost_list_position_ = g->second;
      if (p_.dim == 2)
        build_ghost_list<2>(cells2_, p_.position.data(), p_.kind.data(),
                            ghost_list_position_.data(), n, 2.0 * settings_.h + skin(),
                            ghost_list_);
      else
        build_ghost_list<3>(cells3_, p_.position.data(), p_.kind.data(),
                            ghost_list_position_.data(), n, 2.0 * settings_.h + skin(),
                            ghost_list_);
    } else if (mdbc()) {
      ghost_list_position_.clear();  // the first step builds both lists
      list_position_.clear();
    }
    permute(current, order_, p_.dim, scratch_real_);
    p_.position = std::move(current);
  }
  time_ = s.time;
  step_ = s.step;
  auto optional_reals = [&](const std::string& k) {
    auto it = s.reals.find(k);
    return it == s.reals.end() ? std::vector<double>{} : it->second;
  };
  coupling_.restore([&](const std::string& body) { return optional_reals("body." + body); });
  for (std::size_t e = 0; e < effects_.size(); ++e)
    effects_[e]->restore(optional_reals(fmt::format("effect.{}.{}", e, effects_[e]->name())));
}

}  // namespace wec::sph
