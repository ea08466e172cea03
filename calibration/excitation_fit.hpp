#pragma once
// Excitation transfer function X(ω) from a fixed float in regular waves: the first harmonic of the
// fluid moment on the fixed body divided by the first harmonic of the incident elevation at the
// float position (both phasors over the same whole periods of the same time base). Device-file
// convention: incident η = a cos(ωt) at the float gives M = |X| a cos(ωt + phase).
//
// The elevation can come from a gauge at another x (an empty-tank run or a gauge up-wave of the
// float): for a wave travelling in +x, η(x_f, t) = η(x_g, t − (x_f − x_g)/c), i.e. the phasor
// at the float is the gauge's times e^{−i k (x_f − x_g)}.
#include <span>

#include "calibration/fourier_projection.hpp"

namespace wec::calibration {

struct ExcitationRecord {
  std::span<const double> moment_time;     // s
  std::span<const double> moment;          // N·m about the hinge, + lifts
  std::span<const double> elevation_time;  // s (same clock as moment_time)
  std::span<const double> elevation;       // m
  double omega = 0.0;                      // rad/s
  double settle_time = 0.0;                // s: ignore what comes before (ramp, transient)
  double end_time = 0.0;                   // s: ignore what comes after (reflections); 0 = end
  double gauge_offset = 0.0;  // x_float − x_gauge, m (0 when the gauge is at the float)
  double wavenumber = 0.0;    // k, rad/m (needed only when gauge_offset != 0)
};

struct ExcitationResult {
  double omega = 0.0;
  double amplitude = 0.0;        // |X|, N·m per metre of wave amplitude
  double phase = 0.0;            // rad, in (−π, π]
  double wave_amplitude = 0.0;   // a of the incident first harmonic, m
  double moment_residual = 0.0;  // share of the moment's fluctuation not in its first harmonic
  double elevation_residual = 0.0;
  double second_harmonic_ratio = 0.0;  // |M_2| / |M_1|, how nonlinear the load is
  int periods = 0;
  TimeWindow window;
};

// Throws CalibrationError when the common window is under one period, a record is unresolved,
// or the elevation has no component at ω.
ExcitationResult fit_excitation(const ExcitationRecord& record);

}  // namespace wec::calibration
