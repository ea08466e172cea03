#pragma once
// Height of a regular wave at a gauge of an SPH run: 2 × the first harmonic of the gauge's
// elevation over whole wave periods. Used for the wave a wave maker actually delivers at the
// float (an empty-tank run of the same tank), which a spot-check drives the ROM with, and for
// the resolution study of the wave height.
#include <string>

#include "calibration/fourier_projection.hpp"
#include "calibration/run_record.hpp"

namespace wec::calibration {

struct MeasuredWave {
  double height = 0.0;    // 2 × |first harmonic|, m
  double mean = 0.0;      // mean elevation over the window, m
  double residual = 0.0;  // share of the fluctuation the first harmonic leaves unexplained
  TimeWindow window;      // whole periods, ending at t_to
  int periods = 0;
};

// The longest window of whole periods inside [t_from, t_to] that ends at t_to. Throws
// CalibrationError when the run has no such gauge (listing its channels), when [t_from, t_to]
// is not inside the record, or when not even one period fits.
MeasuredWave measure_wave_height(const RunRecord& run, const std::string& gauge, double period,
                                 double t_from, double t_to);

}  // namespace wec::calibration
