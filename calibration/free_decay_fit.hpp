#pragma once
// Natural period, linear and quadratic damping from free-decay records, by least squares over the
// whole trajectories (not a logarithmic decrement): NLopt's derivative-free BOBYQA adjusts the
// added inertia I_a, B and B_q shared by all records, and each record's initial angle and
// velocity, on parameters scaled to order one, so that the simulated θ(t) of
//   (I + I_a) θ'' = M_hs(θ) − B θ' − B_q θ'|θ'|
// matches every record. Records released from two or more angles separate B from B_q.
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
  bool fit_initial_state = true;  // else θ(t0) = first sample, θ'(t0) = 0
  bool fit_quadratic = true;      // else B_q = 0
  double steps_per_period = 200;  // RK4 resolution of the default simulator
  double xtol_rel = 1e-9;         // on the scaled parameters
  int max_evaluations = 20000;
  DecaySimulator simulator;  // empty: RK4 of pitch_decay_model.hpp
};

struct FreeDecayFit {
  PitchDecayParameters parameters;
  double equilibrium_angle = 0.0;        // rad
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
