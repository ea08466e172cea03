#include "calibration/fourier_projection.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "calibration/calibration_error.hpp"

namespace wec::calibration {

namespace {

// Checks that the record is sorted and consistent and that the window lies inside it.
void check_record(std::span<const double> t, std::span<const double> y, const TimeWindow& w) {
  if (t.size() != y.size())
    throw CalibrationError(
        fmt::format("Fourier projection: {} times but {} values", t.size(), y.size()));
  if (t.size() < 2) throw CalibrationError("Fourier projection: fewer than 2 samples");
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1]))
      throw CalibrationError(
          fmt::format("Fourier projection: times not strictly increasing at sample {}", i));
  if (!(w.end > w.begin))
    throw CalibrationError(
        fmt::format("Fourier projection: empty window [{}, {}] s", w.begin, w.end));
  const double slack = 1e-9 * (t.back() - t.front());
  if (w.begin < t.front() - slack || w.end > t.back() + slack)
    throw CalibrationError(
        fmt::format("Fourier projection: window [{}, {}] s outside the record [{}, {}] s", w.begin,
                    w.end, t.front(), t.back()));
}

// Linear interpolation of the record at time s (inside the record).
double interpolate(std::span<const double> t, std::span<const double> y, double s) {
  if (s <= t.front()) return y.front();
  if (s >= t.back()) return y.back();
  std::size_t lo = 0, hi = t.size() - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (t[mid] <= s ? lo : hi) = mid;
  }
  const double f = (s - t[lo]) / (t[hi] - t[lo]);
  return y[lo] + f * (y[hi] - y[lo]);
}

// Trapezoidal ∫_w weight(t) y(t) dt over the samples inside w plus the interpolated window ends.
template <class Weight>
double integrate(std::span<const double> t, std::span<const double> y, const TimeWindow& w,
                 Weight weight) {
  double sum = 0.0;
  double t_prev = w.begin;
  double f_prev = weight(w.begin) * interpolate(t, y, w.begin);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] <= w.begin || t[i] >= w.end) continue;
    const double f = weight(t[i]) * y[i];
    sum += 0.5 * (f + f_prev) * (t[i] - t_prev);
    t_prev = t[i];
    f_prev = f;
  }
  const double f_end = weight(w.end) * interpolate(t, y, w.end);
  sum += 0.5 * (f_end + f_prev) * (w.end - t_prev);
  return sum;
}

// Largest sample spacing inside the window (the quadrature's resolution).
double largest_step(std::span<const double> t, const TimeWindow& w) {
  double step = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i] > w.begin && t[i - 1] < w.end) step = std::max(step, t[i] - t[i - 1]);
  return step;
}

}  // namespace

TimeWindow whole_periods(double period, double t_from, double t_to) {
  if (!(period > 0.0))
    throw CalibrationError(fmt::format("whole periods: period {} s is not positive", period));
  const double span = t_to - t_from;
  const double n = std::floor(span / period * (1.0 + 1e-12));
  if (n < 1.0)
    throw CalibrationError(fmt::format(
        "whole periods: [{}, {}] s is shorter than one period of {} s", t_from, t_to, period));
  return {t_to - n * period, t_to};
}

double Harmonic::amplitude() const {
  return std::abs(phasor());
}
double Harmonic::phase() const {
  return std::arg(phasor());
}

double window_mean(std::span<const double> t, std::span<const double> y, const TimeWindow& w) {
  check_record(t, y, w);
  return integrate(t, y, w, [](double) { return 1.0; }) / w.length();
}

Harmonic project_harmonic(std::span<const double> t, std::span<const double> y, double omega, int n,
                          const TimeWindow& w) {
  check_record(t, y, w);
  if (n < 1 || !(omega > 0.0))
    throw CalibrationError(
        fmt::format("Fourier projection: harmonic {} of omega {} rad/s is not defined", n, omega));
  const double nw = n * omega;
  const double period = 2.0 * std::numbers::pi / nw;
  if (largest_step(t, w) > period / 4.0)
    throw CalibrationError(fmt::format(
        "Fourier projection: samples {} s apart cannot resolve harmonic {} (period {} s)",
        largest_step(t, w), n, period));
  const double scale = 2.0 / w.length();
  Harmonic h;
  h.cos_coefficient = scale * integrate(t, y, w, [nw](double s) { return std::cos(nw * s); });
  h.sin_coefficient = scale * integrate(t, y, w, [nw](double s) { return std::sin(nw * s); });
  return h;
}

std::vector<Harmonic> project_harmonics(std::span<const double> t, std::span<const double> y,
                                        double omega, int n_max, const TimeWindow& w) {
  std::vector<Harmonic> out;
  for (int n = 1; n <= n_max; ++n) out.push_back(project_harmonic(t, y, omega, n, w));
  return out;
}

double unexplained_fraction(std::span<const double> t, std::span<const double> y, double omega,
                            double mean, std::span<const Harmonic> harmonics, const TimeWindow& w) {
  check_record(t, y, w);
  std::vector<double> fluctuation(y.size()), rest(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) {
    double model = 0.0;
    for (std::size_t k = 0; k < harmonics.size(); ++k) {
      const double nw = static_cast<double>(k + 1) * omega * t[i];
      model +=
          harmonics[k].cos_coefficient * std::cos(nw) + harmonics[k].sin_coefficient * std::sin(nw);
    }
    fluctuation[i] = (y[i] - mean) * (y[i] - mean);
    rest[i] = (y[i] - mean - model) * (y[i] - mean - model);
  }
  const double total = integrate(t, fluctuation, w, [](double) { return 1.0; });
  if (!(total > 0.0)) return 0.0;
  return std::sqrt(integrate(t, rest, w, [](double) { return 1.0; }) / total);
}

}  // namespace wec::calibration
