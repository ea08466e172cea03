#include "rom/excitation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wec::rom {

double Ramp::value(double t) const {
  if (duration <= 0 || t >= duration) return 1.0;
  if (t <= 0) return 0.0;
  return 0.5 * (1 - std::cos(std::numbers::pi * t / duration));
}

namespace {
double sum(const std::vector<Harmonic>& hs, double t) {
  double s = 0;
  for (const auto& h : hs) s += h.amplitude * std::cos(h.omega * t + h.phase);
  return s;
}
}  // namespace

Excitation Excitation::regular(const HydroTables& tables, double H, double T, double ramp) {
  Excitation e;
  const double w = 2 * std::numbers::pi / T;
  const double a = 0.5 * H;
  e.elevation_.push_back({a, w, 0.0});
  e.moment_.push_back({tables.excitation_amplitude_at(w) * a, w, tables.excitation_phase_at(w)});
  e.ramp_.duration = ramp;
  e.omega_rep_ = w;
  return e;
}

Excitation Excitation::irregular(const HydroTables& tables,
                                 const std::vector<waves::WaveComponent>& components, double x0,
                                 double ramp) {
  Excitation e;
  double peak = -1;
  for (const auto& c : components) {
    // a cos(k x0 − ω t + φ) = a cos(ω t + ψ) with ψ = −k x0 − φ
    const double psi = -c.k * x0 - c.phase;
    e.elevation_.push_back({c.amplitude, c.omega, psi});
    e.moment_.push_back({tables.excitation_amplitude_at(c.omega) * c.amplitude, c.omega,
                         psi + tables.excitation_phase_at(c.omega)});
    if (c.amplitude > peak) {
      peak = c.amplitude;
      e.omega_rep_ = c.omega;
    }
  }
  e.ramp_.duration = ramp;
  return e;
}

double Excitation::moment(double t) const {
  return ramp_.value(t) * sum(moment_, t);
}
double Excitation::elevation(double t) const {
  return ramp_.value(t) * sum(elevation_, t);
}

}  // namespace wec::rom
