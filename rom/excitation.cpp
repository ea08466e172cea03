#include "rom/excitation.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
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

namespace {
// Σ a cos(ω t_i + φ) on t_i = i dt by rotating each phasor (re-anchored every 256 samples)
std::vector<double> sample(const std::vector<Harmonic>& hs, std::size_t n, double dt) {
  std::vector<double> v(n, 0.0);
  for (const auto& h : hs) {
    const std::complex<double> step = std::polar(1.0, h.omega * dt);
    std::complex<double> z;
    for (std::size_t i = 0; i < n; ++i) {
      if (i % 256 == 0)
        z = std::polar(h.amplitude, h.omega * dt * static_cast<double>(i) + h.phase);
      v[i] += z.real();
      z *= step;
    }
  }
  return v;
}

}  // namespace

void Excitation::tabulate(double t_end, double dt, bool elevation) {
  const auto n = static_cast<std::size_t>(std::ceil(t_end / dt)) + 3;
  moment_table_ = UniformTable(0.0, dt, sample(moment_, n, dt));
  elevation_table_ = elevation ? UniformTable(0.0, dt, sample(elevation_, n, dt)) : UniformTable();
  for (std::size_t i = 0; i < n; ++i) {
    const double r = ramp_.value(dt * static_cast<double>(i));
    moment_table_.values()[i] *= r;
    if (elevation) elevation_table_.values()[i] *= r;
  }
}

Excitation Excitation::scaled(double f) const {
  Excitation e = *this;
  for (auto& h : e.moment_) h.amplitude *= f;
  for (auto& h : e.elevation_) h.amplitude *= f;
  for (double& v : e.moment_table_.values()) v *= f;
  for (double& v : e.elevation_table_.values()) v *= f;
  return e;
}

double Excitation::moment(double t) const {
  if (!moment_table_.empty()) return moment_table_(t);
  return ramp_.value(t) * sum(moment_, t);
}

double Excitation::elevation(double t) const {
  if (!elevation_table_.empty()) return elevation_table_(t);
  return ramp_.value(t) * sum(elevation_, t);
}

}  // namespace wec::rom
