#pragma once
// Sweeps of the regular-wave power over one variable: the PTO damping C, the wave period T,
// the wave height H, or the device diameter D (Froude scaling of the device, its
// hydrodynamics and the water depth; the wave too when asked, as the seed does not).
// Every point but those of a C sweep is optimised in C unless a fixed C is given.
// OpenMP over the points; each thread builds its own model.
#include <string>
#include <vector>

#include "rom/device_file.hpp"
#include "rom/fidelity.hpp"
#include "rom/optimise.hpp"
#include "rom/power.hpp"

namespace wec::rom {

enum class SweepVariable { C, T, H, D };
SweepVariable parse_sweep_variable(const std::string& name);  // "C", "T", "H", "D"
const char* sweep_variable_name(SweepVariable v);

struct SweepOptions {
  SweepVariable variable = SweepVariable::C;
  std::vector<double> values;  // of the swept variable (C in the PTO's units, T s, H m, D m)
  double H = 0.25, T = 2.8;    // the wave at the points that do not sweep it
  double C = 0;                // fixed damping for T/H/D sweeps; 0 = optimise at every point
  bool scale_wave = false;     // D sweep: scale H by s and T by sqrt(s) with the device
  RegularOptions regular{};
  OptimiseOptions optimise{};  // bounds 0: the bracket centres on each point's linear optimum
};

struct SweepPoint {
  double value = 0;     // of the swept variable
  double H = 0, T = 0;  // the wave at this point
  double D = 0;         // device diameter at this point
  double C = 0;         // damping used (optimal unless fixed), PTO units
  double C_rotational = 0;
  double P = 0;  // W
  double cwr_deep = 0, cwr_finite = 0;
  double linear_C_opt = 0;
  int evaluations = 0;
  double seconds = 0;  // wall time of this point's evaluation(s), excluding model set-up
  bool multimodal = false, at_bound = false;
  std::string error;  // non-empty: this point was refused (e.g. past breaking); others still run
};

std::vector<SweepPoint> sweep(const Device& device, const Fidelity& fidelity,
                              const SweepOptions& options);

}  // namespace wec::rom
