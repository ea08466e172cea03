#pragma once
// PTO damping optimisation with NLopt: maximise mean power over x = log10 C inside bounds.
// A coarse global bracket (a log-spaced scan, or DIRECT-L) finds the peak(s); a derivative-free
// local method (BOBYQA, or COBYLA) refines each peak inside the neighbouring bracket points.
// More than one peak in the bracket is reported as a multi-modal curve, never hidden.
#include <functional>
#include <string>
#include <vector>

namespace wec::rom {

struct OptimiseOptions {
  double C_min = 0, C_max = 0;  // bounds; 0 -> centre ×/÷ 10^decades
  double centre = 1.0;          // e.g. the linear closed-form optimum
  double decades = 2.0;
  int scan_points = 13;
  std::string global = "scan";   // "scan" | "direct-l"
  std::string local = "bobyqa";  // "bobyqa" | "cobyla"
  double xtol_log10 = 1e-4;      // local stop on log10 C
  int max_local_evaluations = 60;
};

struct PowerPoint {
  double C;
  double P;
};

struct Optimum {
  double C_opt = 0, P_opt = 0;
  double C_min = 0, C_max = 0;        // bracket searched
  double local_lo = 0, local_hi = 0;  // bracket of the refined peak
  int evaluations = 0, global_evaluations = 0, local_evaluations = 0;
  int peaks = 0;  // local maxima on the coarse scan
  bool multimodal = false;
  bool at_bound = false;              // best peak at an end of the bracket
  std::vector<double> peak_C;         // refined C of every peak found
  std::vector<PowerPoint> evaluated;  // every evaluation, sorted by C
  std::string method;                 // "scan(13)+bobyqa" etc.
};

// Throws std::invalid_argument on bad options (bounds, method names).
Optimum optimise_damping(const std::function<double(double)>& power, const OptimiseOptions& opt);

}  // namespace wec::rom
