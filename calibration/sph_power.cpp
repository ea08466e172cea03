#include "calibration/sph_power.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "calibration/calibration_error.hpp"

namespace wec::calibration {

namespace {

// Linear interpolation of a series at t (t inside the record).
double at(const std::vector<double>& time, const std::vector<double>& y, double t) {
  const auto it = std::lower_bound(time.begin(), time.end(), t);
  if (it == time.begin()) return y.front();
  if (it == time.end()) return y.back();
  const std::size_t i = static_cast<std::size_t>(it - time.begin());
  const double w = (t - time[i - 1]) / (time[i] - time[i - 1]);
  return (1 - w) * y[i - 1] + w * y[i];
}

}  // namespace

MeanPower mean_pto_power(const RunRecord& run, const std::string& body, double period,
                         int periods) {
  if (!(period > 0) || periods < 1)
    throw CalibrationError("mean_pto_power: the period and the number of periods must be positive");
  const auto& t = run.time;
  if (t.size() < 2 || t.back() - t.front() < period)
    throw CalibrationError(
        fmt::format("{}: the record ({:.3g} s) is shorter than one wave period ({} s)", run.file,
                    t.empty() ? 0.0 : t.back() - t.front(), period));
  MeanPower m;
  m.periods = std::min(periods, static_cast<int>(std::floor((t.back() - t.front()) / period)));
  m.t1 = t.back();
  m.t0 = m.t1 - m.periods * period;
  const std::string energy = body + ".pto_energy", power = body + ".pto_power";
  if (run.series.count(energy)) {
    const auto& e = run.series.at(energy);
    m.power = (at(t, e, m.t1) - at(t, e, m.t0)) / (m.t1 - m.t0);
    m.source = energy;
    return m;
  }
  const auto& p = run.channel(power);  // throws, listing the channels, when absent
  double integral = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double a = std::max(t[i - 1], m.t0), b = std::min(t[i], m.t1);
    if (b <= a) continue;
    integral += 0.5 * (at(t, p, a) + at(t, p, b)) * (b - a);
  }
  m.power = integral / (m.t1 - m.t0);
  m.source = power;
  return m;
}

}  // namespace wec::calibration
