#pragma once
// Added inertia I_a(ω) and radiation damping B(ω) from a forced (prescribed) pitch oscillation
// θ(t) = θ0 + θa sin(ωt + φ), by Fourier projection of the hydrodynamic moment that remains after
// removing body inertia and hydrostatics.
//
// Body equation about the hinge:  I θ'' = M_fluid + M_gravity + M_hold, where M_hold is the moment
// the prescribed motion applies. The radiation part of the fluid moment is M_rad = −I_a θ'' − B θ'
// (first harmonic), so with M_hs = static fluid + gravity moment at angle θ (ROM convention, +
// lifts):
//   holding moment:  R = M_hold − I θ'' + M_hs(θ)      = I_a θ'' + B θ'
//   fluid moment:    R = −(M_fluid − M_static_fluid(θ)) = I_a θ'' + B θ'
// With Θ the phasor of θ's first harmonic and R1 that of R:  R1/Θ = −ω² I_a + i ω B.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "calibration/calibration_error.hpp"
#include "calibration/fourier_projection.hpp"

namespace wec::calibration {

// Which moment the record holds (both about the hinge, N·m, + lifts the float).
enum class MeasuredMoment {
  holding,  // the moment that holds the body to its path (needs the body inertia)
  fluid,    // the fluid's moment on the body (gravity not included)
};

struct ForcedOscillationRecord {
  std::span<const double> time;    // s
  std::span<const double> theta;   // rad, the realised motion
  std::span<const double> moment;  // N·m
  double omega = 0.0;              // rad/s, the forcing frequency
  double settle_time = 0.0;        // s: samples before it are transient and ignored
};

struct ForcedOscillationModel {
  MeasuredMoment measured = MeasuredMoment::holding;
  double inertia = 0.0;  // body inertia about the hinge, kg·m² (used for `holding`)
  // The static moment at angle θ contained in the measured moment: for `holding`, gravity plus
  // buoyancy (the ROM's M_hs); for `fluid`, the still-water fluid moment only.
  std::function<double(double)> static_moment;
};

struct ForcedOscillationResult {
  double omega = 0.0;            // rad/s
  double amplitude = 0.0;        // θa of the realised motion, rad
  double added_inertia = 0.0;    // I_a(ω), kg·m²
  double damping = 0.0;          // B(ω), N·m·s/rad (equivalent linear, at this amplitude)
  double motion_residual = 0.0;  // share of θ's fluctuation not in its first harmonic
  double moment_residual = 0.0;  // share of R's fluctuation not in its first harmonic
  int periods = 0;               // whole periods projected
  // stationarity, from the first and the last projected period alone (0 with one period):
  // I_a and B of the last less those of the first, and |Z_last − Z_first| / |Z|
  double added_inertia_change = 0.0, damping_change = 0.0, drift = 0.0;
  TimeWindow window;
};

// Throws CalibrationError when the record is too short (under one settled period), unresolved,
// or the motion has no first harmonic.
ForcedOscillationResult fit_forced_oscillation(const ForcedOscillationRecord& record,
                                               const ForcedOscillationModel& model);

// Quadratic drag B_q θ'|θ'| has the first-harmonic (Lorentz) equivalent linear damping
// B + (8/3π) B_q ω θa. From fits at one ω and two or more amplitudes, least squares over
// (ω θa, B_eq) gives the linear B and B_q. Throws if fewer than two distinct amplitudes.
struct DampingSplit {
  double linear = 0.0;     // N·m·s/rad
  double quadratic = 0.0;  // N·m·s²/rad²
};
DampingSplit split_quadratic_damping(std::span<const ForcedOscillationResult> same_omega);

// One B_q shared by every frequency, a linear B per frequency: least squares of
// B_eq(ω_j, θa) = B_j + (8/3π) B_q ω_j θa over fits at several frequencies (each at two or more
// amplitudes). Pooling the within-frequency slopes weights each frequency by the spread of its
// amplitudes, so a single noisy pair cannot dominate. Throws if no frequency has two distinct
// amplitudes.
double pooled_quadratic_damping(std::span<const ForcedOscillationResult> fits);

// An added stiffness ΔK separated from the added inertia: the in-phase impedance of each fit,
// I_app = −Re(R1/Θ)/ω² (its added_inertia), is taken as A_g − ΔK/ω² with one ΔK and, per
// amplitude group g (amplitudes within 5%), one constant A_g; least squares over every fit
// (I_app units). Identifiable only because ΔK/ω² varies over the band and A_g is assumed not
// to: `residual` (RMS misfit / |A|) says how well that holds. The corrected I_a(ω) =
// I_app + ΔK/ω². Throws AddedStiffnessUnderdetermined unless some amplitude has two or more
// distinct frequencies.
struct StiffnessSplit {
  double added_stiffness = 0.0;  // ΔK, N·m/rad
  double added_inertia = 0.0;    // A, the mean of A_g, kg·m² (the table keeps I_app + ΔK/ω²)
  double residual = 0.0;         // RMS(I_app − A_g + ΔK/ω²) / |A|
};
// Too few forced periods to split ΔK from I_a: a plan still being made (`wec calibrate
// --preview`) can fit without ΔK until they are in.
struct AddedStiffnessUnderdetermined : CalibrationError {
  using CalibrationError::CalibrationError;
};
StiffnessSplit split_added_stiffness(std::span<const ForcedOscillationResult> fits);

}  // namespace wec::calibration
