#include "sph/bodies/motion_law.hpp"

#include <algorithm>
#include <cmath>

#include "sph/bodies/rigid_motion.hpp"

namespace wec::sph {

double Ramp::value(double t) const {
  if (duration <= 0.0 || t >= duration) return 1.0;
  if (t <= 0.0) return 0.0;
  return kind == Kind::Linear ? t / duration : 0.5 * (1.0 - std::cos(M_PI * t / duration));
}

double Ramp::rate(double t) const {
  if (duration <= 0.0 || t >= duration || t <= 0.0) return 0.0;
  return kind == Kind::Linear ? 1.0 / duration
                              : 0.5 * M_PI / duration * std::sin(M_PI * t / duration);
}

double Ramp::accel(double t) const {
  if (duration <= 0.0 || t >= duration || t <= 0.0 || kind == Kind::Linear) return 0.0;
  const double w = M_PI / duration;
  return 0.5 * w * w * std::cos(w * t);
}

Ramp::Kind Ramp::parse(const std::string& name) {
  if (name == "linear") return Kind::Linear;
  if (name == "cosine") return Kind::Cosine;
  throw MotionError("ramp: unknown kind '" + name + "' (linear or cosine)");
}

RampedHarmonics::RampedHarmonics(double omega, std::vector<Harmonic> terms, Ramp ramp, double start,
                                 double offset)
    : omega_(omega), terms_(std::move(terms)), ramp_(ramp), start_(start), offset_(offset) {
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw MotionError("harmonic motion: angular frequency must be positive");
  for (const auto& h : terms_)
    if (h.multiple < 1) throw MotionError("harmonic motion: harmonic multiples start at 1");
}

void RampedHarmonics::harmonics(double tau, double& s, double& ds, double& dds) const {
  s = ds = dds = 0.0;
  for (const auto& h : terms_) {
    const double w = h.multiple * omega_, arg = w * tau + h.phase;
    s += h.amplitude * std::sin(arg);
    ds += h.amplitude * w * std::cos(arg);
    dds -= h.amplitude * w * w * std::sin(arg);
  }
}

double RampedHarmonics::value(double t) const {
  if (t <= start_) return offset_;
  double s, ds, dds;
  harmonics(t - start_, s, ds, dds);
  return offset_ + ramp_.value(t - start_) * s;
}

double RampedHarmonics::rate(double t) const {
  if (t <= start_) return 0.0;
  const double tau = t - start_;
  double s, ds, dds;
  harmonics(tau, s, ds, dds);
  return ramp_.rate(tau) * s + ramp_.value(tau) * ds;
}

double RampedHarmonics::accel(double t) const {
  if (t <= start_) return 0.0;
  const double tau = t - start_;
  double s, ds, dds;
  harmonics(tau, s, ds, dds);
  return ramp_.accel(tau) * s + 2.0 * ramp_.rate(tau) * ds + ramp_.value(tau) * dds;
}

TabulatedLaw::TabulatedLaw(std::vector<double> t, std::vector<double> s,
                           Interpolation interpolation)
    : interpolation_(interpolation), t_(std::move(t)), s_(std::move(s)) {
  if (t_.size() < 2 || t_.size() != s_.size())
    throw MotionError("motion table: needs at least two (t, value) pairs of equal length");
  for (std::size_t i = 1; i < t_.size(); ++i)
    if (!(t_[i] > t_[i - 1])) throw MotionError("motion table: times must increase strictly");
  const std::size_t n = t_.size();
  m_.assign(n, 0.0);
  if (interpolation_ == Interpolation::monotone) {
    // Fritsch–Carlson: 0 at a local extremum, else a weighted harmonic mean of the neighbouring
    // secant slopes (never steeper than 3x the smaller one, so each segment stays monotone)
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double h0 = t_[i] - t_[i - 1], h1 = t_[i + 1] - t_[i];
      const double d0 = (s_[i] - s_[i - 1]) / h0, d1 = (s_[i + 1] - s_[i]) / h1;
      if (d0 * d1 <= 0.0) continue;
      const double w0 = 2 * h1 + h0, w1 = h1 + 2 * h0;
      m_[i] = (w0 + w1) / (w0 / d0 + w1 / d1);
    }
    return;
  }
  // natural cubic spline: second derivatives m_ from the tridiagonal system (Thomas algorithm)
  if (n < 3) return;
  std::vector<double> diag(n, 1.0), upper(n, 0.0), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t_[i] - t_[i - 1], h1 = t_[i + 1] - t_[i];
    const double lower = h0 / 6;
    diag[i] = (h0 + h1) / 3;
    upper[i] = h1 / 6;
    rhs[i] = (s_[i + 1] - s_[i]) / h1 - (s_[i] - s_[i - 1]) / h0;
    const double f = lower / diag[i - 1];  // eliminate the lower diagonal
    diag[i] -= f * upper[i - 1];
    rhs[i] -= f * rhs[i - 1];
  }
  for (std::size_t i = n - 2; i >= 1; --i) m_[i] = (rhs[i] - upper[i] * m_[i + 1]) / diag[i];
}

std::size_t TabulatedLaw::segment(double t) const {
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - t_.begin());
  return std::clamp<std::size_t>(i, 1, t_.size() - 1) - 1;
}

double TabulatedLaw::value(double t) const {
  if (t <= t_.front()) return s_.front();
  if (t >= t_.back()) return s_.back();
  const std::size_t i = segment(t);
  const double h = t_[i + 1] - t_[i];
  if (interpolation_ == Interpolation::monotone) {
    const double x = (t - t_[i]) / h, x2 = x * x, x3 = x2 * x;
    return (2 * x3 - 3 * x2 + 1) * s_[i] + (x3 - 2 * x2 + x) * h * m_[i] +
           (3 * x2 - 2 * x3) * s_[i + 1] + (x3 - x2) * h * m_[i + 1];
  }
  const double a = (t_[i + 1] - t) / h, b = 1 - a;
  return a * s_[i] + b * s_[i + 1] +
         ((a * a * a - a) * m_[i] + (b * b * b - b) * m_[i + 1]) * h * h / 6;
}

double TabulatedLaw::rate(double t) const {
  if (t <= t_.front() || t >= t_.back()) return 0.0;
  const std::size_t i = segment(t);
  const double h = t_[i + 1] - t_[i];
  if (interpolation_ == Interpolation::monotone) {
    const double x = (t - t_[i]) / h, x2 = x * x;
    return (6 * x2 - 6 * x) * (s_[i] - s_[i + 1]) / h + (3 * x2 - 4 * x + 1) * m_[i] +
           (3 * x2 - 2 * x) * m_[i + 1];
  }
  const double a = (t_[i + 1] - t) / h, b = 1 - a;
  return (s_[i + 1] - s_[i]) / h - (3 * a * a - 1) / 6 * h * m_[i] +
         (3 * b * b - 1) / 6 * h * m_[i + 1];
}

double TabulatedLaw::accel(double t) const {
  if (t <= t_.front() || t >= t_.back()) return 0.0;
  const std::size_t i = segment(t);
  const double h = t_[i + 1] - t_[i];
  if (interpolation_ == Interpolation::monotone) {
    const double x = (t - t_[i]) / h;
    return ((12 * x - 6) * (s_[i] - s_[i + 1]) / h + (6 * x - 4) * m_[i] +
            (6 * x - 2) * m_[i + 1]) /
           h;
  }
  const double a = (t_[i + 1] - t) / h;
  return a * m_[i] + (1 - a) * m_[i + 1];
}

}  // namespace wec::sph
