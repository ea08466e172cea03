#pragma once
// PTO control beyond a damper, and limits on the motion and the machine:
//  - control `damping`: C alone (the PTO spring stays the device file's pto.stiffness);
//  - control `damping+stiffness`: C and the PTO spring K_pto together (K_pto < 0 allowed:
//    reactive control, the PTO then returns power to the float over part of each cycle);
//  - limits: pitch excursion (the end stops, or --max-pitch), PTO force, PTO stroke.
// The optimiser maximises the mean absorbed power with NLopt. Without limits (or when the
// unconstrained optimum respects them) the answer is the unconstrained one, unchanged; otherwise
// COBYLA with one nonlinear inequality constraint per limit, g = response / limit − 1 <= 0 (a
// constraint, not a penalty), started from the best feasible point of the coarse scan.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "rom/device_file.hpp"
#include "rom/linear_theory.hpp"
#include "rom/optimise.hpp"

namespace wec::rom {

enum class ControlKind { Damping, DampingStiffness };
// "damping" | "damping+stiffness"; throws std::invalid_argument naming both.
ControlKind parse_control(const std::string& name);
const char* control_name(ControlKind k);

struct Control {
  double C = 0;      // PTO damping, the PTO's units (N·s/m linear cylinder, N·m·s/rad rotary)
  double K_pto = 0;  // PTO spring about θ_eq, N·m/rad
};

// What one evaluation of a control gives. Amplitudes: in a regular wave the largest excursion
// over the averaging window (the first harmonic's amplitude in the frequency domain); in an
// irregular sea the significant value 2σ (σ the RMS about θ_eq, or of the force, or of the
// stroke) over the record, in both domains.
struct ControlResponse {
  double mean_power = 0;      // absorbed by the PTO (mean of the damper's C r² θ'²), W
  double supplied_power = 0;  // mean of the PTO power that flows back into the float, W
  double pitch_up = 0;        // excursion above θ_eq, rad
  double pitch_down = 0;      // excursion below θ_eq, rad
  double force = 0;           // PTO force on the cylinder, N (rotary: moment, N·m)
  double stroke = 0;          // cylinder stroke about θ_eq, m (rotary: rad)
  bool runaway = false;       // the float capsized or ran away (time domain): no mean, P = 0
};

struct Limits {
  static constexpr double none = std::numeric_limits<double>::infinity();
  double pitch_up = none, pitch_down = none;  // rad, allowed excursion above / below θ_eq
  double force = none;                        // N (rotary: N·m)
  double stroke = none;                       // m (rotary: rad)
  std::string pitch_source;  // e.g. "end stops [-0.3, 0.4] rad" or "--max-pitch 0.2"
  bool any() const;
  // Names of the limits the response reaches (g >= -tolerance), e.g. "pitch (end stops ...)".
  std::vector<std::string> active(const ControlResponse& r, double tolerance = 1e-3) const;
  // max over the limits of response / limit − 1 (<= 0: feasible); -inf without limits.
  double violation(const ControlResponse& r) const;
};

// The device file's limits: end stops [θmin, θmax] -> excursions θmax − θ_eq above and
// θ_eq − θmin below; pto.max_force, pto.max_stroke.
Limits device_limits(const PtoSpec& pto, double theta_eq);
// The tighter of two sets of limits (sources joined).
Limits tighter(const Limits& a, const Limits& b);

struct ControlOptions {
  ControlKind kind = ControlKind::Damping;
  OptimiseOptions damping{};    // bracket and methods for C (log10 C)
  double K_fixed = 0;           // damping only: the PTO spring used, N·m/rad
  double K_min = 0, K_max = 0;  // damping+stiffness: bounds on K_pto (K_min < K_max)
  int K_scan_points = 9;        // coarse grid in K_pto (damping+stiffness)
  Control start{};              // a good guess (the linear closed form), scanned too
  // damping+stiffness: false = no grid, BOBYQA from `start` inside start.C ×/÷ 10^local_decades
  // and start.K_pto ± local_K_fraction (K_max − K_min) (time-domain levels seeded by the
  // frequency-domain optimum: rom/power.hpp seed_from_frequency_domain)
  bool coarse_scan = true;
  double local_decades = 0.5, local_K_fraction = 0.15;
  Limits limits{};
  int max_constrained_evaluations = 200;
};

struct ControlPoint {
  Control u;
  ControlResponse r;
};

struct ControlOptimum {
  Control u;
  ControlResponse r;
  bool constrained = false;         // the limits changed the answer (COBYLA stage ran)
  bool feasible = true;             // the answer respects every limit (to 1e-4)
  std::vector<std::string> active;  // limits the answer reaches
  Optimum damping_scan;             // damping only: the 1-D scan + local stage (peaks, bracket)
  int evaluations = 0;
  std::string method;
  std::vector<ControlPoint> evaluated;  // every evaluation in order
};

// Options for `kind` around the linear closed form at `lc`: damping: the bracket centred on
// linear_optimal_damping, K_fixed the device file's spring; damping+stiffness: the bracket
// centred on the reactive optimum's C = B / r², K_pto in [−0.9 K, K + 2 max(0, K_react)] with
// K = K_hs + ΔK (K + K_pto > 0: statically stable) and K_react = ω²(I + I_a) − K, start there.
// `base` supplies the methods, scan points and any explicit C bounds.
ControlOptions control_options(const LinearCoefficients& lc, ControlKind kind,
                               const OptimiseOptions& base);

// Throws std::invalid_argument on bad options.
ControlOptimum optimise_control(const std::function<ControlResponse(const Control&)>& evaluate,
                                const ControlOptions& options);

}  // namespace wec::rom
