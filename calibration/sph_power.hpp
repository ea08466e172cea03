#pragma once
// Mean PTO power of an SPH run (a hinged body with a PTO, docs/SCENES_BODIES.md): the PTO work
// over a window of whole wave periods at the end of the record, from the body's pto_energy series
// (the solver's exact time integral of the PTO power), or the mean of pto_power when there is no
// energy series.
#include <string>

#include "calibration/run_record.hpp"

namespace wec::calibration {

struct MeanPower {
  double power = 0.0;         // W (per metre of width in 2D)
  double t0 = 0.0, t1 = 0.0;  // window, s
  int periods = 0;
  std::string source;  // the series used
};

// The last `periods` whole periods of length `period` of the record (fewer when the record is
// shorter, at least one). Throws CalibrationError when the body has no PTO series or the record
// is shorter than one period.
MeanPower mean_pto_power(const RunRecord& run, const std::string& body, double period, int periods);

}  // namespace wec::calibration
