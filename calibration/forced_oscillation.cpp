#include "calibration/forced_oscillation.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include "calibration/calibration_error.hpp"

namespace wec::calibration {

ForcedOscillationResult fit_forced_oscillation(const ForcedOscillationRecord& record,
                                               const ForcedOscillationModel& model) {
  const auto& t = record.time;
  if (record.theta.size() != t.size() || record.moment.size() != t.size() || t.empty())
    throw CalibrationError(
        fmt::format("forced oscillation: record sizes differ (time {}, theta {}, moment {})",
                    t.size(), record.theta.size(), record.moment.size()));
  if (!(record.omega > 0.0))
    throw CalibrationError(
        fmt::format("forced oscillation: omega {} rad/s is not positive", record.omega));
  if (!model.static_moment)
    throw CalibrationError("forced oscillation: no static (hydrostatic) moment given");
  const double period = 2.0 * std::numbers::pi / record.omega;
  ForcedOscillationResult out;
  out.omega = record.omega;
  out.window = whole_periods(period, std::max(record.settle_time, t.front()), t.back());
  out.periods = static_cast<int>(std::lround(out.window.length() / period));

  // motion: mean and first harmonic of the realised θ
  const double theta_mean = window_mean(t, record.theta, out.window);
  const Harmonic theta1 = project_harmonic(t, record.theta, record.omega, 1, out.window);
  const std::complex<double> Theta = theta1.phasor();
  out.amplitude = std::abs(Theta);
  if (!(out.amplitude > 1e-9))
    throw CalibrationError(fmt::format(
        "forced oscillation: the motion has no component at omega {} rad/s", record.omega));
  out.motion_residual = unexplained_fraction(t, record.theta, record.omega, theta_mean,
                                             std::span(&theta1, 1), out.window);
  if (out.motion_residual > 0.3)
    throw CalibrationError(fmt::format(
        "forced oscillation: the motion is not a sinusoid at omega {} rad/s ({:.0f}% of it is "
        "in other frequencies)",
        record.omega, 100 * out.motion_residual));

  // remainder R = I_a θ'' + B θ' (time domain for the static part, which may be nonlinear)
  std::vector<double> r(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double m_static = model.static_moment(record.theta[i]);
    r[i] = model.measured == MeasuredMoment::holding ? record.moment[i] + m_static
                                                     : -(record.moment[i] - m_static);
  }
  // body inertia is linear in θ, so its first harmonic is exactly −ω² I Θ: remove it there
  auto impedance = [&](const TimeWindow& w) {  // −ω² I_a + i ω B over the window
    const std::complex<double> theta_w =
        project_harmonic(t, record.theta, record.omega, 1, w).phasor();
    std::complex<double> R1 = project_harmonic(t, r, record.omega, 1, w).phasor();
    if (model.measured == MeasuredMoment::holding)
      R1 += record.omega * record.omega * model.inertia * theta_w;
    return R1 / theta_w;
  };
  const double w2 = record.omega * record.omega;
  const std::complex<double> z = impedance(out.window);
  out.added_inertia = -z.real() / w2;
  out.damping = z.imag() / record.omega;
  if (out.periods >= 2) {  // stationarity: the first against the last whole period
    const std::complex<double> first = impedance({out.window.begin, out.window.begin + period});
    const std::complex<double> last = impedance({out.window.end - period, out.window.end});
    out.added_inertia_change = -(last.real() - first.real()) / w2;
    out.damping_change = (last.imag() - first.imag()) / record.omega;
    out.drift = std::abs(last - first) / std::abs(z);
  }

  // residual of the remainder about its own first harmonic (inertia removed in time domain here)
  const double w2i = record.omega * record.omega * model.inertia;
  if (model.measured == MeasuredMoment::holding)
    for (std::size_t i = 0; i < t.size(); ++i) r[i] += w2i * (record.theta[i] - theta_mean);
  const double r_mean = window_mean(t, r, out.window);
  const Harmonic r1_clean = project_harmonic(t, r, record.omega, 1, out.window);
  out.moment_residual =
      unexplained_fraction(t, r, record.omega, r_mean, std::span(&r1_clean, 1), out.window);
  return out;
}

DampingSplit split_quadratic_damping(std::span<const ForcedOscillationResult> same_omega) {
  // least squares B_eq = B + c·u with u = (8/3π) ω θa
  double su = 0, sb = 0, suu = 0, sub = 0;
  const double n = static_cast<double>(same_omega.size());
  for (const auto& f : same_omega) {
    if (std::abs(f.omega - same_omega.front().omega) > 1e-9 * f.omega)
      throw CalibrationError(fmt::format(
          "damping split: fits at omega {} and {} rad/s mixed; split one frequency at a time",
          same_omega.front().omega, f.omega));
    const double u = 8.0 / (3.0 * std::numbers::pi) * f.omega * f.amplitude;
    su += u;
    sb += f.damping;
    suu += u * u;
    sub += u * f.damping;
  }
  const double det = n * suu - su * su;
  if (same_omega.size() < 2 || !(det > 1e-12 * suu * n))
    throw CalibrationError(
        "damping split: needs forced oscillations at two or more distinct amplitudes");
  DampingSplit s;
  s.quadratic = (n * sub - su * sb) / det;
  s.linear = (sb - s.quadratic * su) / n;
  return s;
}

double pooled_quadratic_damping(std::span<const ForcedOscillationResult> fits) {
  // eliminating each B_j leaves B_q = Σ (u − ū_j)(B_eq − B̄_j) / Σ (u − ū_j)², sums over every fit,
  // ū_j and B̄_j the means at its frequency
  double sxy = 0, sxx = 0, scale = 0;
  std::vector<bool> done(fits.size(), false);
  for (std::size_t i = 0; i < fits.size(); ++i) {
    if (done[i]) continue;
    std::vector<std::size_t> group;
    for (std::size_t j = i; j < fits.size(); ++j)
      if (!done[j] && std::abs(fits[j].omega - fits[i].omega) <= 1e-9 * fits[i].omega) {
        group.push_back(j);
        done[j] = true;
      }
    double mu = 0, mb = 0;
    for (auto j : group) {
      mu += 8.0 / (3.0 * std::numbers::pi) * fits[j].omega * fits[j].amplitude;
      mb += fits[j].damping;
    }
    mu /= static_cast<double>(group.size());
    mb /= static_cast<double>(group.size());
    for (auto j : group) {
      const double du = 8.0 / (3.0 * std::numbers::pi) * fits[j].omega * fits[j].amplitude - mu;
      sxy += du * (fits[j].damping - mb);
      sxx += du * du;
      scale += mu * mu;
    }
  }
  if (!(sxx > 1e-12 * scale))
    throw CalibrationError(
        "quadratic damping from forced runs: needs some frequency forced at two or more distinct "
        "amplitudes");
  return sxy / sxx;
}

StiffnessSplit split_added_stiffness(std::span<const ForcedOscillationResult> fits) {
  // I_app = A_g − ΔK x with x = 1/ω², one line per amplitude group g (amplitudes within 5%):
  // the in-phase moment of a particle float also depends on θa, and pooling the within-group
  // deviations keeps that out of ΔK
  std::vector<std::size_t> order(fits.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return fits[a].amplitude < fits[b].amplitude; });
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t i : order)
    if (groups.empty() || fits[i].amplitude > 1.05 * fits[groups.back().front()].amplitude)
      groups.push_back({i});
    else
      groups.back().push_back(i);
  auto x_of = [&](std::size_t i) { return 1.0 / (fits[i].omega * fits[i].omega); };
  double sxx = 0, sxy = 0, scale = 0;
  std::vector<double> mx(groups.size()), my(groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (std::size_t i : groups[g]) {
      mx[g] += x_of(i);
      my[g] += fits[i].added_inertia;
    }
    mx[g] /= static_cast<double>(groups[g].size());
    my[g] /= static_cast<double>(groups[g].size());
    for (std::size_t i : groups[g]) {
      const double dx = x_of(i) - mx[g];
      sxx += dx * dx;
      sxy += dx * (fits[i].added_inertia - my[g]);
      scale += mx[g] * mx[g];
    }
  }
  if (!(sxx > 1e-12 * scale))
    throw AddedStiffnessUnderdetermined(
        "added stiffness from forced runs: needs forced runs at two or more distinct frequencies "
        "at one amplitude");
  const double slope = sxy / sxx;  // = −ΔK
  StiffnessSplit s;
  s.added_stiffness = -slope;
  double ss = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const double a = my[g] - slope * mx[g];
    s.added_inertia += a / static_cast<double>(groups.size());
    for (std::size_t i : groups[g]) {
      const double e = fits[i].added_inertia - (a + slope * x_of(i));
      ss += e * e;
    }
  }
  s.residual = std::sqrt(ss / static_cast<double>(fits.size())) / std::abs(s.added_inertia);
  return s;
}

}  // namespace wec::calibration
