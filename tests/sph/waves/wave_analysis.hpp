#pragma once
// Test helpers for wave records: zero up-crossing heights and periods after t0, and the two-gauge
// separation of incident and reflected waves (Goda & Suzuki 1976) at one frequency. The same
// analysis as tools/plot_validation.py wave-tank.
#include <cmath>
#include <complex>
#include <vector>

namespace wec::sph::wavetest {

struct Waves {
  std::vector<double> heights, periods;
};

// Heights (crest − trough between successive up-crossings) and periods of eta(t) for t >= t0,
// about the mean over that window.
inline Waves zero_upcrossing(const std::vector<double>& t, const std::vector<double>& eta,
                             double t0) {
  std::vector<double> tt, e;
  double mean = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0) {
      tt.push_back(t[i]);
      e.push_back(eta[i]);
      mean += eta[i];
    }
  Waves w;
  if (tt.size() < 3) return w;
  mean /= static_cast<double>(e.size());
  for (double& v : e) v -= mean;
  std::vector<double> up;
  std::vector<std::size_t> up_index;
  for (std::size_t i = 0; i + 1 < e.size(); ++i)
    if (e[i] < 0.0 && e[i + 1] >= 0.0) {
      up.push_back(tt[i] - e[i] * (tt[i + 1] - tt[i]) / (e[i + 1] - e[i]));
      up_index.push_back(i + 1);
    }
  for (std::size_t k = 0; k + 1 < up.size(); ++k) {
    double hi = -1e300, lo = 1e300;
    for (std::size_t i = up_index[k]; i < up_index[k + 1]; ++i) {
      hi = std::max(hi, e[i]);
      lo = std::min(lo, e[i]);
    }
    w.heights.push_back(hi - lo);
    w.periods.push_back(up[k + 1] - up[k]);
  }
  return w;
}

struct Separation {
  double incident = 0.0, reflected = 0.0;  // amplitudes, m
};

// eta = Re[(A_i e^{−ikx} + A_r e^{ikx}) e^{iωt}] at x = 0 (e1) and x = dx (e2), from the complex
// amplitudes at ω over the samples given (a whole number of periods).
inline Separation two_gauge(const std::vector<double>& t, const std::vector<double>& e1,
                            const std::vector<double>& e2, double dx, double k, double omega) {
  using C = std::complex<double>;
  C a1 = 0.0, a2 = 0.0;
  double m1 = 0.0, m2 = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    m1 += e1[i];
    m2 += e2[i];
  }
  m1 /= static_cast<double>(t.size());
  m2 /= static_cast<double>(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const C phase = std::exp(C(0.0, -omega * t[i]));  // e^{iωt} component
    a1 += (e1[i] - m1) * phase;
    a2 += (e2[i] - m2) * phase;
  }
  a1 *= 2.0 / static_cast<double>(t.size());
  a2 *= 2.0 / static_cast<double>(t.size());
  const C p = std::exp(C(0.0, -k * dx)), q = std::exp(C(0.0, k * dx));
  // [1 1; p q] [ai ar]^T = [a1 a2]^T
  const C det = q - p;
  return {std::abs((q * a1 - a2) / det), std::abs((a2 - p * a1) / det)};
}

}  // namespace wec::sph::wavetest
