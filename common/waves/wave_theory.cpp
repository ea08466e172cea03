#include "common/waves/wave_theory.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include <fmt/format.h>

namespace wec::waves {

namespace {
constexpr double pi = std::numbers::pi;

void require_positive(double v, const char* what) {
  if (!(v > 0.0) || std::isnan(v))
    throw WaveError(fmt::format("wave: {} = {} must be > 0", what, v));
}

// tanh(k h), coth-free: 1 in deep water.
double tanh_kh(double k, double depth) {
  return std::isinf(depth) ? 1.0 : std::tanh(k * depth);
}
}  // namespace

double wavenumber(double omega, double depth, double g) {
  require_positive(omega, "omega");
  require_positive(depth, "depth");
  require_positive(g, "g");
  const double k_deep = omega * omega / g;
  if (std::isinf(depth)) return k_deep;
  // Eckart (1952) estimate, then Newton on f(k) = g k tanh(kh) − ω² (convex for k > 0, so
  // Newton from either side converges monotonically after the first step).
  double k = k_deep / std::sqrt(std::tanh(k_deep * depth));
  for (int it = 0; it < 50; ++it) {
    const double t = std::tanh(k * depth);
    const double f = g * k * t - omega * omega;
    const double df = g * t + g * k * depth * (1.0 - t * t);
    const double dk = f / df;
    k -= dk;
    if (std::abs(dk) <= 1e-15 * k) break;
  }
  return k;
}

double RegularWave::omega() const {
  require_positive(T, "T");
  return 2.0 * pi / T;
}
double RegularWave::k() const {
  return wavenumber(omega(), depth, g);
}
double RegularWave::wavelength() const {
  return 2.0 * pi / k();
}
double RegularWave::celerity() const {
  return omega() / k();
}
double RegularWave::group_velocity() const {
  const double kk = k();
  if (std::isinf(depth)) return 0.5 * omega() / kk;
  const double kh = kk * depth;
  // 2kh/sinh(2kh) underflows gracefully to 0 for large kh.
  const double ratio = kh > 350.0 ? 0.0 : 2.0 * kh / std::sinh(2.0 * kh);
  return 0.5 * omega() / kk * (1.0 + ratio);
}

double incident_power_deep(double H, double T, double rho, double g) {
  return rho * g * g * H * H * T / (32.0 * pi);
}

double incident_power(double H, double T, double depth, double rho, double g) {
  const RegularWave w{H, T, depth, g, rho};
  return rho * g * H * H * w.group_velocity() / 8.0;
}

double breaking_height(double T, double depth, double g) {
  const RegularWave w{1.0, T, depth, g};
  const double k = w.k();
  return 0.142 * (2.0 * pi / k) * tanh_kh(k, depth);
}

void check_breaking(double H, double T, double depth, bool allow, double g) {
  require_positive(H, "H");
  require_positive(T, "T");
  require_positive(depth, "depth");
  const double Hb = breaking_height(T, depth, g);
  if (H > Hb && !allow) {
    const RegularWave w{H, T, depth, g};
    throw WaveError(fmt::format(
        "wave H = {:g} m, T = {:g} s in depth {:g} m is past Miche's breaking limit H_b = {:.4g} m "
        "(0.142 λ tanh kh, λ = {:.4g} m); set allow_breaking = true to run it anyway",
        H, T, depth, Hb, w.wavelength()));
  }
}

double stokes2_second_harmonic_amplitude(const RegularWave& w) {
  const double k = w.k(), a = w.amplitude();
  if (std::isinf(w.depth) || k * w.depth > 20.0) return 0.5 * k * a * a;
  const double kh = k * w.depth;
  const double sh = std::sinh(kh);
  return 0.25 * k * a * a * std::cosh(kh) * (2.0 + std::cosh(2.0 * kh)) / (sh * sh * sh);
}

double stokes2_elevation(const RegularWave& w, double x, double t) {
  const double th = w.k() * x - w.omega() * t;
  return w.amplitude() * std::cos(th) + stokes2_second_harmonic_amplitude(w) * std::cos(2.0 * th);
}

double elevation(const std::vector<WaveComponent>& sea, double x, double t) {
  double eta = 0.0;
  for (const auto& c : sea) eta += c.amplitude * std::cos(c.k * x - c.omega * t + c.phase);
  return eta;
}

namespace {
// Pierson-Moskowitz shape in x = ω/ωp, unit area: p(x) = 5 x^-5 exp(−(5/4) x^-4).
double pm_shape(double x) {
  return 5.0 * std::pow(x, -5.0) * std::exp(-1.25 * std::pow(x, -4.0));
}
double peak_enhancement(double x, double gamma) {
  if (gamma == 1.0) return 1.0;
  const double sigma = x <= 1.0 ? 0.07 : 0.09;
  const double r = std::exp(-(x - 1.0) * (x - 1.0) / (2.0 * sigma * sigma));
  return std::pow(gamma, r);
}
// ∫ p(x) γ^r(x) dx: 1 plus the peak excess, which lives within ±10σ of x = 1 (Simpson, 4000
// panels).
double jonswap_area(double gamma) {
  if (gamma == 1.0) return 1.0;
  const double a = 0.1, b = 2.5;
  const int n = 4000;
  const double h = (b - a) / n;
  double s = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double x = a + i * h;
    const double f = pm_shape(x) * (peak_enhancement(x, gamma) - 1.0);
    s += f * (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
  }
  return 1.0 + s * h / 3.0;
}
void check_sea(double Hs, double Tp, double gamma) {
  require_positive(Hs, "Hs");
  require_positive(Tp, "Tp");
  if (!(gamma >= 1.0 && gamma <= 20.0))
    throw WaveError(fmt::format("wave: JONSWAP gamma = {} must be in [1, 20]", gamma));
}
}  // namespace

JonswapSpectrum::JonswapSpectrum(double Hs, double Tp, double gamma)
    : Hs_(Hs), wp_(0.0), gamma_(gamma), area_(1.0) {
  check_sea(Hs, Tp, gamma);
  wp_ = 2.0 * pi / Tp;
  area_ = jonswap_area(gamma);
}

double JonswapSpectrum::density(double omega) const {
  if (!(omega > 0.0)) return 0.0;
  const double x = omega / wp_;
  return Hs_ * Hs_ / 16.0 / wp_ * pm_shape(x) * peak_enhancement(x, gamma_) / area_;
}

double jonswap_density(double omega, double Hs, double Tp, double gamma) {
  return JonswapSpectrum(Hs, Tp, gamma).density(omega);
}

std::vector<WaveComponent> irregular_sea(double Hs, double Tp, double gamma, double depth,
                                         int n_components, unsigned seed, double g) {
  const JonswapSpectrum spectrum(Hs, Tp, gamma);
  if (n_components < 1)
    throw WaveError(fmt::format("wave: n_components = {} must be >= 1", n_components));
  const double wp = spectrum.peak_omega();
  const double w0 = irregular_band_low * wp, w1 = irregular_band_high * wp;
  const double dw = (w1 - w0) / n_components;
  const double i0 = std::ceil(w0 / dw);
  // mt19937's output sequence is fixed by the standard; the phase is formed from it by hand
  // (std::uniform_real_distribution is not specified bit for bit).
  std::mt19937 gen(seed);
  std::vector<WaveComponent> sea;
  sea.reserve(static_cast<std::size_t>(n_components));
  for (int i = 0; i < n_components; ++i) {
    const double w = (i0 + i) * dw;
    const double s = spectrum.density(w);
    const double phase = 2.0 * pi * (static_cast<double>(gen()) / 4294967296.0);
    sea.push_back({std::sqrt(2.0 * s * dw), w, wavenumber(w, depth, g), phase});
  }
  return sea;
}

}  // namespace wec::waves
