#pragma once
// Linear wave excitation moment from the transfer function X(ω): for an incident wave
// η(x0, t) = Σ a_i cos(ω_i t + ψ_i) at the float (x0 = sphere centre), the moment is
// M(t) = r(t) Σ |X(ω_i)| a_i cos(ω_i t + ψ_i + arg X(ω_i)), with r(t) a half-cosine ramp.
#include <vector>

#include "common/waves/wave_theory.hpp"
#include "rom/device_file.hpp"
#include "rom/uniform_table.hpp"

namespace wec::rom {

struct Ramp {
  double duration = 0.0;  // s; 0 = no ramp
  double value(double t) const;
};

struct Harmonic {
  double amplitude;  // N·m (moment) or m (elevation)
  double omega;      // rad/s
  double phase;      // rad
};

class Excitation {
 public:
  // Regular linear wave of height H and period T, time origin at a crest over the float.
  static Excitation regular(const HydroTables& tables, double H, double T, double ramp);
  // Irregular sea from wave components η = Σ a cos(k x − ω t + φ), evaluated at x0.
  static Excitation irregular(const HydroTables& tables,
                              const std::vector<waves::WaveComponent>& components, double x0,
                              double ramp);

  // Replaces the sums by cubic interpolation on a uniform grid over [0, t_end] (a sea of
  // hundreds of components is then as cheap as one); dt should resolve the highest ω well
  // (ω_max dt <= 0.2 keeps the interpolation error below 1e-5 of each component).
  // The elevation is tabulated too when asked (the nonlinear Froude–Krylov level and recorded
  // series need it; without a table it is the direct sum).
  void tabulate(double t_end, double dt, bool elevation = true);
  bool tabulated() const { return !moment_table_.empty(); }
  bool elevation_tabulated() const { return !elevation_table_.empty(); }
  // The same excitation for a wave f times higher (a linear transfer function: every amplitude,
  // and any table, times f).
  Excitation scaled(double f) const;

  double moment(double t) const;     // N·m, ramped
  double elevation(double t) const;  // m at the float, ramped
  // The frequency used for the constant-coefficient radiation level: the regular wave's ω,
  // or the spectral peak for an irregular sea.
  double representative_omega() const { return omega_rep_; }
  const std::vector<Harmonic>& moment_harmonics() const { return moment_; }
  const std::vector<Harmonic>& elevation_harmonics() const { return elevation_; }
  const Ramp& ramp() const { return ramp_; }

 private:
  std::vector<Harmonic> moment_, elevation_;
  Ramp ramp_;
  double omega_rep_ = 0.0;
  UniformTable moment_table_, elevation_table_;  // ramped values on a grid (irregular seas)
};

}  // namespace wec::rom
