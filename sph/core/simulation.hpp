#pragma once
// A weakly-compressible SPH simulation (formulation: docs/DESIGN.md "SPH: the formulation"): owns
// its particles, bodies and effects, and advances them with the symplectic predictor-corrector
// scheme and a variable time step. No global state: several simulations may live in one process.
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/bodies/body_motion.hpp"
#include "sph/core/body_coupling.hpp"
#include "sph/core/cell_list.hpp"
#include "sph/core/id_slot_map.hpp"
#include "sph/core/mirror_halo.hpp"
#include "sph/core/neighbour_list.hpp"
#include "sph/core/pair_loop.hpp"
#include "sph/core/particle_effect.hpp"
#include "sph/core/particle_shifting.hpp"
#include "sph/core/particles.hpp"
#include "sph/core/resolution.hpp"
#include "sph/core/tait_eos.hpp"

namespace wec::sph {

// Thrown when the run cannot continue (non-finite fields, time step collapse).
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How boundary particles get their density (docs/DESIGN.md "Boundaries"): dbc, the continuity
// equation as the fluid (Crespo et al. 2007); mdbc, extrapolated from the fluid around a ghost
// node mirrored through the wall (sph/core/mdbc.hpp).
enum class BoundaryCondition { dbc, mdbc };

struct SolverSettings {
  int dim = 2;
  double dp = 0.0;                                   // m, initial particle spacing
  double h = 0.0;                                    // m, smoothing length
  TaitEos eos;                                       // rho0, c0, gamma
  std::array<double, 3> gravity{};                   // m/s^2, first `dim` components (2D: x, z)
  PairModel model;                                   // density diffusion and viscosity
  double cfl = 0.2;                                  // Courant number
  double dt_floor_factor = 0.05;                     // dt >= dt_floor_factor h / c0
  std::array<double, 3> grid_lower{}, grid_upper{};  // region the cell grid covers
  BoundaryCondition boundary = BoundaryCondition::dbc;
  // 3D: a symmetry plane y = *symmetry_y (sph/core/mirror_halo.hpp); the particles are the half
  // y > *symmetry_y, and body loads are those of the whole symmetric body
  std::optional<double> symmetry_y;
  // resolution levels (sph/core/resolution.hpp): 1 = every particle at dp (the uniform pair
  // loop); more = particles of level L have spacing dp / 2^L (the variable-resolution loop)
  int levels = 1;
  // `[effects.shifting]` (sph/core/particle_shifting.hpp): none = no shifting pass
  ShiftingSettings shifting;
  Resolution resolution() const { return {dim, dp, h, eos.rho0, levels}; }
  double mass() const;  // rho0 dp^dim: of a particle of level 0
};

// Wall time a simulation has spent in each part of its steps (s), for the run summary and the
// benchmarks: what a faster step has to attack, and what stays serial.
struct StepTimes {
  double neighbours = 0.0;  // cell sort, neighbour list (and mDBC ghost list) builds
  double rates = 0.0;       // EOS, pair loop (and mDBC boundary densities)
  double integrate = 0.0;   // time step, predictor and corrector updates, list coverage test
  double bodies = 0.0;      // body loads and rigid placement
  double effects = 0.0;     // damping and relaxation zones, wave makers, particle shifting
  double total() const { return neighbours + rates + integrate + bodies + effects; }
};

// Checkpointable state, by name (the layout of sph/io's Checkpoint).
struct SimulationState {
  double time = 0.0;
  long long step = 0;
  std::map<std::string, std::vector<double>> reals;
  std::map<std::string, std::vector<long long>> integers;
};

class Simulation {
 public:
  // `particles` in creation order (id = index); every body particle's id lies in its body's range.
  // With settings.boundary == mdbc, `ghost_offset` holds for every particle (by id, 3 world
  // components each, zero for fluid) the offset to its ghost node at t = 0; the offsets of a
  // moving body turn with it.
  Simulation(SolverSettings settings, Particles particles, std::vector<Body> bodies,
             std::vector<std::unique_ptr<ParticleEffect>> effects,
             std::vector<double> ghost_offset = {});
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  void step();  // one predictor-corrector step with a new dt

  double time() const { return time_; }
  long long steps() const { return step_; }
  long long neighbour_list_builds() const { return list_builds_; }  // re-sorts included
  double last_dt() const { return last_dt_; }
  const StepTimes& step_times() const { return times_; }
  const SolverSettings& settings() const { return settings_; }
  const Particles& particles() const { return p_; }  // current, cell-sorted order
  // The slot of each particle id in particles() now (rebuilt with every cell sort).
  const IdSlotMap& id_slots() const { return slots_; }
  std::size_t fluid_count() const { return fluid_count_; }
  std::vector<double> pressures() const;  // EOS of the current densities
  const std::vector<Body>& bodies() const { return coupling_.bodies(); }
  // With a symmetry plane: the mirror images of the particles near it (empty otherwise).
  const MirrorHalo& mirror_halo() const { return halo_; }
  // With a symmetry plane: how many times a step took a fluid particle through it and the
  // particle was reflected back (since this object was made; step_impl says why).
  long long plane_crossings() const { return plane_crossings_; }
  // Fluid load on a body at the last corrector (zero if the body neither moves nor needs it);
  // with a symmetry plane, the load on the whole symmetric body.
  const BodyLoad& body_load(std::size_t b) const { return coupling_.load(b); }

  SimulationState save() const;
  void restore(const SimulationState& state);  // on a simulation built from the same scene

 private:
  template <int Dim>
  void step_impl();
  template <int Dim>
  void sort_by_cell(bool with_saved_state);
  template <int Dim>
  bool list_still_covers() const;
  template <int Dim>
  void compute_rates();
  // the fields the pair loop (and the shifting pass) read, at the particles' current state
  PairInput pair_input() const;
  // particle shifting: the shifts for a step of dt from the state of the last evaluation, and
  // adding them to the fluid's positions
  template <int Dim>
  void compute_shift(double dt);
  template <int Dim>
  void apply_shift();
  template <int Dim>
  double time_step() const;
  template <int Dim>
  double variable_time_step() const;
  // the particle mass of each body (by index): its particles' level's
  std::vector<double> body_particle_masses(const Particles& p) const;
  // checks the particles' levels and smoothing lengths, filling in the default ones
  void check_resolution();
  bool variable() const { return settings_.levels > 1; }
  template <int Dim>
  void place_ghosts();
  bool mdbc() const { return settings_.boundary == BoundaryCondition::mdbc; }

  SolverSettings settings_;
  Particles p_;
  IdSlotMap slots_;
  BodyCoupling coupling_;
  std::vector<std::unique_ptr<ParticleEffect>> effects_;
  std::size_t fluid_count_ = 0;
  double time_ = 0.0, last_dt_ = 0.0;
  long long step_ = 0;
  long long plane_crossings_ = 0;
  StepTimes times_;

  // Skin of the neighbour list: two particles can approach by 2 max|x - x_n| within a step
  // (of the finest level's h: the list is rebuilt before a fine pair can cross it).
  double skin() const { return 0.1 * settings_.resolution().finest_smoothing_length(); }
  // the largest pair distance the list holds: the largest support 2h plus the skin
  double list_radius() const { return 2.0 * settings_.h + skin(); }

  CellList<2> cells2_;
  CellList<3> cells3_;
  NeighbourList neighbours_;
  MirrorHalo halo_;  // symmetry plane only
  PairScratch pair_scratch_;
  // positions the neighbour list was built on: it holds every pair within 2h until some
  // particle has moved half a skin from there (then re-sort and rebuild); empty = no list yet
  std::vector<double> list_position_;
  long long list_builds_ = 0;
  // mDBC: ghost offsets by id (3 per particle, t = 0), the ghost nodes (sorted, dim per particle),
  // the fluid around them and where they were at its build
  std::vector<double> ghost_offset_;
  std::vector<double> ghost_, ghost_list_position_;
  NeighbourList ghost_list_;
  PairLoopFunction<2> loop2_ = nullptr;
  PairLoopFunction<3> loop3_ = nullptr;

  // work arrays (cell-sorted like p_)
  std::vector<double> pressure_, sound_, inv_density_, density_rate_, acceleration_, viscous_rate_;
  std::vector<double> position_n_, velocity_n_, density_n_;  // state at t_n during a step
  std::vector<double> particle_mass_;                        // variable resolution only
  std::vector<double> shift_;                                // particle shifting only
  ShiftingScratch shifting_scratch_;
  std::vector<int> level_by_id_;         // variable resolution only
  std::vector<double> smoothing_by_id_;  // variable resolution only
  std::vector<std::uint32_t> fluid_prefix_;
  std::vector<std::size_t> order_;
  std::vector<double> scratch_real_;
  std::vector<std::int64_t> scratch_int64_;
  std::vector<int> scratch_int_;
};

}  // namespace wec::sph
