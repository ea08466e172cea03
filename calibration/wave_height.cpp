#include "calibration/wave_height.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "calibration/calibration_error.hpp"

namespace wec::calibration {

MeasuredWave measure_wave_height(const RunRecord& run, const std::string& gauge, double period,
                                 double t_from, double t_to) {
  if (!(period > 0)) throw CalibrationError("measure_wave_height: the period must be positive");
  const auto& eta = run.channel(gauge);  // throws, listing the channels, when absent
  const auto& t = run.time;
  // a little slack for an end time written with fewer digits than the clock has
  const double slack = 1e-9 * std::max(1.0, std::abs(t_to));
  if (t.size() < 2 || t_from < t.front() - slack || t_to > t.back() + slack || !(t_from < t_to))
    throw CalibrationError(fmt::format(
        "{}: the window [{:.4g}, {:.4g}] s is not inside the record [{:.4g}, {:.4g}] s", run.file,
        t_from, t_to, t.empty() ? 0.0 : t.front(), t.empty() ? 0.0 : t.back()));
  MeasuredWave w;
  w.window = whole_periods(period, std::max(t_from, t.front()), std::min(t_to, t.back()));
  w.periods = static_cast<int>(std::lround(w.window.length() / period));
  const double omega = 2 * std::numbers::pi / period;
  const std::vector<Harmonic> h{project_harmonic(t, eta, omega, 1, w.window)};
  w.mean = window_mean(t, eta, w.window);
  w.height = 2 * h[0].amplitude();
  w.residual = unexplained_fraction(t, eta, omega, w.mean, h, w.window);
  return w;
}

}  // namespace wec::calibration
