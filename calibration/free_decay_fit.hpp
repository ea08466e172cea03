#pragma once
// Natural period, linear and quadratic damping from free-decay records, by least squares over the
// whole trajectories (not a logarithmic decrement): NLopt's derivative-free BOBYQA adjusts the
// added inertia I_a, B and B_q shared by all records, an equilibrium offset Δ shared by all
// records, and each record's initial angle and velocity, on parameters scaled to order one, so
// that θ(t) = Δ + ψ(t), with ψ simulated from
//   (I + I_a) ψ'' = M_hs(ψ) − B ψ' − B_q ψ'|ψ'|,
// matches every record. Records released from two or more angles separate B from B_q.
// The offset: a particle model does not float at the exact hydrostatic equilibrium of the body
// (with dynamic boundary particles the fluid stays about dp/2 off the hull), so the record
// oscillates about θ_eq + Δ. The restoring curve is taken as M_hs shifted by Δ, which for small Δ
// is a constant static moment M_0 = K Δ added to M_hs; Δ is reported, not carried into the ROM.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "calibration/pitch_decay_model.hpp"

namespace wec::calibration {

struct DecayRecord {
  std::string name;           // for messages and provenance
  std::vector<double> time;   // s, from the release on
  std::vector<double> theta;  // rad
};

// Simulates θ at the sample times from (θ0, θ'0); the default is simulate_pitch_decay (RK4).
using DecaySimulator = std::function<std::vector<double>(
    const PitchDecayParameters&, double theta0, double omega0, std::span<const double> time)>;

struct FreeDecayOptions {
  bool fit_initial_state = true;       // else θ(t0) = first sample, θ'(t0) = 0
  bool fit_quadratic = true;           // else B_q = 0
  bool fit_equilibrium_offset = true;  // else Δ = 0: the record oscillates about M_hs's θ_eq
  double steps_per_period = 200;       // RK4 resolution of the default simulator
  double xtol_rel = 1e-9;              // on the scaled parameters
  int max_evaluations = 20000;
  DecaySimulator simulator;  // empty: RK4 of pitch_decay_model.hpp
};

struct FreeDecayFit {
  PitchDecayParameters parameters;
  double equilibrium_angle = 0.0;  // θ_eq of M_hs(θ_eq) = 0 (the model's), rad
  // per record: Δ_r, record r oscillates about θ_eq + Δ_r, rad (one per record because the SPH
  // float's rest angle depends on its release: 0.065 / 0.120 rad after 0.1 / 0.2 rad in 3D at
  // dp 0.2 m), and M_0 = K Δ_r, the constant moment it amounts to, N·m
  std::vector<double> equilibrium_offset, static_moment;
  double stiffness = 0.0;                // K = −dM_hs/dθ at equilibrium, N·m/rad
  double natural_period = 0.0;           // 2π sqrt((I + I_a)/K), s
  double damping_ratio = 0.0;            // B / (2 sqrt(K (I + I_a)))
  std::vector<double> initial_angle;     // per record, rad
  std::vector<double> initial_velocity;  // per record, rad/s
  std::vector<double> residual;          // per record: RMS(θ − θ_model) / max|θ(t) − θ_eq|
  int evaluations = 0;
  std::string algorithm;
};

// Throws CalibrationError for empty or unusable records (under one oscillation) or a failed
// optimisation.
FreeDecayFit fit_free_decay(std::span<const DecayRecord> records, const PitchDecayModel& model,
                            const FreeDecayOptions& options = {});

}  // namespace wec::calibration
