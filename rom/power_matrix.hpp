#pragma once
// Power matrix over irregular sea states (Hs × Tp; JONSWAP or Pierson–Moskowitz), OpenMP over
// the sea states, and the annual energy from a scatter table of hours per sea state.
#include <string>
#include <vector>

#include "rom/control.hpp"
#include "rom/device_file.hpp"
#include "rom/fidelity.hpp"
#include "rom/power.hpp"

namespace wec::rom {

enum class MatrixDamping {
  Fixed,          // one C for every sea state
  LinearOptimum,  // the closed-form linear optimum at each Tp (regular wave at ωp)
  Optimise        // NLopt at every sea state: tens of evaluations each (instant at the
                  // frequency-domain `linear` level, seconds per sea state when integrated)
};

struct PowerMatrixOptions {
  std::vector<double> Hs, Tp;
  MatrixDamping damping = MatrixDamping::LinearOptimum;
  double C = 0;  // for Fixed
  IrregularOptions irregular{};
  int optimise_scan_points = 9;
  double optimise_decades = 1.5;               // bracket half-width about the linear optimum
  ControlKind control = ControlKind::Damping;  // for Optimise
  Limits limits{};            // for Optimise, with the device file's (end stops, max force/stroke)
  bool device_limits = true;  // take the device file's limits too
  // Optimise at a time-domain level, when search_record_periods > 0: start from the
  // frequency-domain optimum of the same sea (linear level), search C within ×/÷
  // 10^search_decades of it (search_scan_points, then BOBYQA; with stiffness a local box) on the
  // first search_record_periods of the record, then integrate the whole record once at the
  // control found. Off by default: on the 1:10 linear-theory device at nonlinear-hydrostatics it
  // is 2.4x faster but misses the full-record optimum by up to 39% in P for Hs >= 0.24 m (the
  // short record is not representative there; docs/PERFORMANCE.md). 0: the full record.
  double search_record_periods = 0;
  double search_decades = 1.5;
  int search_scan_points = 7;
};

struct PowerMatrix {
  std::vector<double> Hs, Tp;
  // row-major: [i * Tp.size() + j] for Hs[i], Tp[j]
  std::vector<double> P, C, cwr_deep, cwr_finite, incident_deep;
  std::vector<double> K_pto;           // PTO spring used, N·m/rad
  std::vector<double> supplied_power;  // mean power the PTO puts into the float, W
  std::vector<std::string> active;     // Optimise with limits: the limits reached ("; "-joined)
  std::vector<std::string> note;       // non-empty: why the cell is empty (e.g. past breaking)
  long evaluations = 0;
  double at(std::size_t i, std::size_t j) const { return P[i * Tp.size() + j]; }
};

PowerMatrix power_matrix(const Device& device, const Fidelity& fidelity,
                         const PowerMatrixOptions& options);

struct ScatterCell {
  double Hs, Tp, hours;  // hours per year in this sea state
};
// CSV with a header "Hs,Tp,hours" ('#' comment lines allowed). Throws input::InputError.
std::vector<ScatterCell> read_scatter_table(const std::string& file);

struct AnnualEnergy {
  double energy_J = 0;    // Σ P(Hs, Tp) × hours × 3600
  double hours = 0;       // Σ hours (8766 for a full year)
  double mean_power = 0;  // energy / (hours × 3600), W
};
// P at each scatter cell by bilinear interpolation in the matrix; a cell outside the matrix or
// on an empty matrix cell (with hours > 0) is an error naming the cell.
AnnualEnergy annual_energy(const PowerMatrix& m, const std::vector<ScatterCell>& scatter);

}  // namespace wec::rom
