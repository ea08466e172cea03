#include "calibration/excitation_fit.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <fmt/format.h>

#include "calibration/calibration_error.hpp"

namespace wec::calibration {

ExcitationResult fit_excitation(const ExcitationRecord& rec) {
  if (!(rec.omega > 0.0))
    throw CalibrationError(
        fmt::format("excitation fit: omega {} rad/s is not positive", rec.omega));
  if (rec.moment_time.empty() || rec.elevation_time.empty())
    throw CalibrationError("excitation fit: empty moment or elevation record");
  if (rec.gauge_offset != 0.0 && !(rec.wavenumber > 0.0))
    throw CalibrationError("excitation fit: a gauge offset needs the wavenumber");
  const double period = 2.0 * std::numbers::pi / rec.omega;

  // common window of whole periods inside both records
  const double from =
      std::max({rec.settle_time, rec.moment_time.front(), rec.elevation_time.front()});
  double to = std::min(rec.moment_time.back(), rec.elevation_time.back());
  if (rec.end_time > 0.0) to = std::min(to, rec.end_time);
  ExcitationResult out;
  out.omega = rec.omega;
  out.window = whole_periods(period, from, to);
  out.periods = static_cast<int>(std::lround(out.window.length() / period));

  const auto m = project_harmonics(rec.moment_time, rec.moment, rec.omega, 2, out.window);
  const Harmonic eta =
      project_harmonic(rec.elevation_time, rec.elevation, rec.omega, 1, out.window);
  std::complex<double> eta_float = eta.phasor();
  if (rec.gauge_offset != 0.0) eta_float *= std::polar(1.0, -rec.wavenumber * rec.gauge_offset);
  out.wave_amplitude = std::abs(eta_float);
  if (!(out.wave_amplitude > 1e-9))
    throw CalibrationError(
        fmt::format("excitation fit: the elevation has no component at omega {} rad/s", rec.omega));
  const std::complex<double> x = m[0].phasor() / eta_float;
  out.amplitude = std::abs(x);
  out.phase = std::arg(x);
  out.second_harmonic_ratio = m[0].amplitude() > 0.0 ? m[1].amplitude() / m[0].amplitude() : 0.0;
  out.moment_residual = unexplained_fraction(rec.moment_time, rec.moment, rec.omega,
                                             window_mean(rec.moment_time, rec.moment, out.window),
                                             std::span(m.data(), 1), out.window);
  out.elevation_residual = unexplained_fraction(
      rec.elevation_time, rec.elevation, rec.omega,
      window_mean(rec.elevation_time, rec.elevation, out.window), std::span(&eta, 1), out.window);
  return out;
}

}  // namespace wec::calibration
