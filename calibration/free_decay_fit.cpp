#include "calibration/free_decay_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>
#include <Eigen/Dense>
#include <nlopt.hpp>

#include "calibration/calibration_error.hpp"

namespace wec::calibration {

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

// What the zero crossings and peaks of one record say: damped period and damping ratio.
struct DecayEstimate {
  double damped_period = 0.0;
  double damping_ratio = 0.0;
  double amplitude = 0.0;           // max |θ − θ_eq|
  double three_periods_time = 0.0;  // time after about three damped periods (first-stage window)
  double initial_angle = 0.0, initial_velocity = 0.0;  // from the first samples
};

void check_record(const DecayRecord& r) {
  if (r.time.size() != r.theta.size())
    throw CalibrationError(fmt::format("free decay '{}': {} times but {} angles", r.name,
                                       r.time.size(), r.theta.size()));
  if (r.time.size() < 20)
    throw CalibrationError(
        fmt::format("free decay '{}': {} samples are too few", r.name, r.time.size()));
  for (std::size_t i = 1; i < r.time.size(); ++i)
    if (!(r.time[i] > r.time[i - 1]))
      throw CalibrationError(
          fmt::format("free decay '{}': times not strictly increasing at sample {}", r.name, i));
}

// Crossings of θ_eq with hysteresis (the signal must pass ±5% of the first amplitude), and the
// largest excursion between successive crossings, give the damped period and the log decrement.
DecayEstimate estimate_decay(const DecayRecord& r, double theta_eq) {
  DecayEstimate e;
  for (double th : r.theta) e.amplitude = std::max(e.amplitude, std::abs(th - theta_eq));
  if (!(e.amplitude > 0.0))
    throw CalibrationError(
        fmt::format("free decay '{}': the record never leaves equilibrium", r.name));
  const double band = 0.05 * e.amplitude;
  std::vector<double> crossings, peaks;
  int side = 0;  // sign of the last excursion beyond the band
  double last_change = r.time.front();
  double peak = 0.0;
  for (std::size_t i = 0; i < r.theta.size(); ++i) {
    const double psi = r.theta[i] - theta_eq;
    if (i > 0 && (psi >= 0) != (r.theta[i - 1] - theta_eq >= 0)) {
      const double p0 = r.theta[i - 1] - theta_eq;
      last_change = r.time[i - 1] + (r.time[i] - r.time[i - 1]) * p0 / (p0 - psi);
    }
    const int s = psi > band ? 1 : (psi < -band ? -1 : 0);
    if (s != 0 && s != side) {
      if (side != 0) {
        crossings.push_back(last_change);
        peaks.push_back(peak);
      }
      side = s;
      peak = 0.0;
    }
    peak = std::max(peak, std::abs(psi));
  }
  if (crossings.size() < 3)
    throw CalibrationError(
        fmt::format("free decay '{}': under one oscillation about θ_eq + Δ = {} rad ({} crossings)",
                    r.name, theta_eq, crossings.size()));
  e.damped_period =
      2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  // log decrement per half period from the excursions well above the noise
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k + 1 < peaks.size() && peaks[k + 1] > 0.2 * e.amplitude; ++k) {
    sum += std::log(peaks[k] / peaks[k + 1]);
    ++n;
  }
  const double delta = n > 0 ? 2.0 * sum / n : 0.0;
  e.damping_ratio = std::max(0.0, delta / std::sqrt(two_pi * two_pi + delta * delta));
  e.three_periods_time = crossings.size() >= 7 ? crossings[6] : r.time.back();

  // initial state: least-squares quadratic over the first twentieth of a period (noise-robust)
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  std::size_t used = 0;
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    const double s = r.time[i] - r.time.front();
    if (s > e.damped_period / 20 && used >= 5) break;
    const Eigen::Vector3d phi(1.0, s, s * s);
    a += phi * phi.transpose();
    b += phi * r.theta[i];
    ++used;
  }
  const Eigen::Vector3d c = a.ldlt().solve(b);
  e.initial_angle = c[0];
  e.initial_velocity = c[1];
  return e;
}

// Where a record oscillates about, without the model: the midrange of its second half, refined
// from the extremes of the completed half-cycles about it (the last three, weighted 1:2:1, which
// cancels the decay to first order). The fit adjusts it further.
double estimate_center(const DecayRecord& r) {
  const std::size_t half = r.theta.size() / 2;
  const auto [lo, hi] =
      std::minmax_element(r.theta.begin() + static_cast<std::ptrdiff_t>(half), r.theta.end());
  const double c0 = 0.5 * (*lo + *hi);
  double amplitude = 0.0;
  for (double th : r.theta) amplitude = std::max(amplitude, std::abs(th - c0));
  const double band = 0.05 * amplitude;
  std::vector<double> extremes;  // θ at the largest |θ − c0| of each completed half-cycle
  int side = 0;
  double extreme = r.theta.front();
  for (double th : r.theta) {
    const double psi = th - c0;
    const int s = psi > band ? 1 : (psi < -band ? -1 : 0);
    if (s != 0 && s != side) {
      if (side != 0) extremes.push_back(extreme);
      side = s;
      extreme = th;
    }
    if (std::abs(th - c0) > std::abs(extreme - c0)) extreme = th;
  }
  const std::size_t n = extremes.size();
  if (n >= 3) return 0.25 * (extremes[n - 3] + 2.0 * extremes[n - 2] + extremes[n - 1]);
  if (n == 2) return 0.5 * (extremes[0] + extremes[1]);
  return c0;
}

struct Problem {
  std::span<const DecayRecord> records;
  std::vector<std::size_t> used;  // samples per record entering the objective
  const DecaySimulator* simulate;
  const FreeDecayOptions* options;
  // scaling: physical = base + scale * x
  std::vector<double> base, scale;
  std::vector<double> weight;  // per record: 1 / (N A²)
  int evaluations = 0;
};

PitchDecayParameters parameters_of(const Problem& p, const std::vector<double>& phys) {
  PitchDecayParameters q;
  q.added_inertia = phys[0];
  q.linear_damping = phys[1];
  q.quadratic_damping = p.options->fit_quadratic ? phys[2] : 0.0;
  return q;
}

std::vector<double> physical(const Problem& p, const double* x) {
  std::vector<double> phys(p.base.size());
  for (std::size_t i = 0; i < phys.size(); ++i) phys[i] = p.base[i] + p.scale[i] * x[i];
  return phys;
}

// The parameter vector: I_a, B, [B_q], [Δ_r per record], then (θ0, θ'0) per record.
std::size_t offset_index(const Problem& p, std::size_t r) {
  return (p.options->fit_quadratic ? 3 : 2) + r;
}
// Index of record r's initial angle (its velocity follows it).
std::size_t state_index(const Problem& p, std::size_t r) {
  return offset_index(p, 0) + (p.options->fit_equilibrium_offset ? p.records.size() : 0) + 2 * r;
}
double offset_of(const Problem& p, const std::vector<double>& phys, std::size_t r) {
  return p.options->fit_equilibrium_offset ? phys[offset_index(p, r)] : 0.0;
}

// Sum of squared, amplitude-normalised misfits over the records.
double misfit(const Problem& p, const std::vector<double>& phys,
              std::vector<double>* per_record = nullptr) {
  const PitchDecayParameters q = parameters_of(p, phys);
  double total = 0.0;
  for (std::size_t r = 0; r < p.records.size(); ++r) {
    const auto& rec = p.records[r];
    const double delta = offset_of(p, phys, r);
    const std::size_t n = p.used[r];
    double th0 = rec.theta.front(), w0 = 0.0;
    if (p.options->fit_initial_state) {
      th0 = phys[state_index(p, r)];
      w0 = phys[state_index(p, r) + 1];
    }
    std::vector<double> model;
    try {
      model = (*p.simulate)(q, th0 - delta, w0, std::span(rec.time.data(), n));
    } catch (const CalibrationError&) {
      return std::numeric_limits<double>::max() / 4;  // unphysical corner: steer away
    }
    double ss = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      ss += (model[i] + delta - rec.theta[i]) * (model[i] + delta - rec.theta[i]);
    if (per_record) per_record->push_back(ss / static_cast<double>(n));
    total += p.weight[r] * ss * static_cast<double>(rec.time.size()) / static_cast<double>(n);
  }
  return total;
}

double objective(unsigned n, const double* x, double* grad, void* data) {
  (void)n;
  (void)grad;  // derivative-free
  auto& p = *static_cast<Problem*>(data);
  ++p.evaluations;
  return misfit(p, physical(p, x));
}

// One BOBYQA run from x (updated in place) over the first `used` samples of each record.
void minimise(Problem& p, std::vector<double>& x, const std::vector<double>& lo,
              const std::vector<double>& hi) {
  nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(x.size()));
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(objective, &p);
  opt.set_xtol_abs(p.options->xtol_rel);
  opt.set_ftol_rel(1e-14);
  opt.set_maxeval(p.options->max_evaluations);
  opt.set_initial_step(std::vector<double>(x.size(), 0.02));
  double f = 0.0;
  try {
    opt.optimize(x, f);
  } catch (const std::exception& e) {
    throw CalibrationError(fmt::format("free decay fit: NLopt BOBYQA failed: {}", e.what()));
  }
}

}  // namespace

FreeDecayFit fit_free_decay(std::span<const DecayRecord> records, const PitchDecayModel& model,
                            const FreeDecayOptions& options) {
  if (records.empty()) throw CalibrationError("free decay fit: no records");
  if (!model.hydrostatic_moment) throw CalibrationError("free decay fit: no hydrostatic moment");
  for (const auto& r : records) check_record(r);

  // equilibrium and stiffness of the restoring moment, then first guesses from each record
  FreeDecayFit fit;
  const Equilibrium eq = find_equilibrium(model.hydrostatic_moment, records.front().theta.back());
  fit.equilibrium_angle = eq.angle;
  fit.stiffness = eq.stiffness;
  std::vector<double> delta0;  // first guesses of the equilibrium offsets
  for (const auto& r : records)
    delta0.push_back(options.fit_equilibrium_offset ? estimate_center(r) - eq.angle : 0.0);
  std::vector<DecayEstimate> est;
  double td = 0.0, zeta = 0.0;
  for (std::size_t k = 0; k < records.size(); ++k) {
    const auto& r = records[k];
    est.push_back(estimate_decay(r, eq.angle + delta0[k]));
    td += est.back().damped_period / static_cast<double>(records.size());
    zeta += est.back().damping_ratio / static_cast<double>(records.size());
  }
  const double omega_n = two_pi / td / std::sqrt(1.0 - std::min(zeta * zeta, 0.9));
  const double total0 = eq.stiffness / (omega_n * omega_n);
  const double b_crit = 2.0 * std::sqrt(eq.stiffness * total0);
  double a_max = 0.0;
  for (const auto& e : est) a_max = std::max(a_max, e.amplitude);

  // scaled parameters: I_a, B, [B_q], [Δ_r per record], then (θ0, θ'0) per record
  Problem p{records, {}, nullptr, &options, {}, {}, {}, 0};
  std::vector<double> lo, hi;
  auto add = [&](double base, double scale, double l, double h) {
    p.base.push_back(base);
    p.scale.push_back(scale);
    lo.push_back(l);
    hi.push_back(h);
  };
  add(total0 - model.inertia, total0, -0.7, 3.0);
  add(zeta * b_crit, b_crit, -1.0 - zeta, 2.0);
  if (options.fit_quadratic) add(0.0, b_crit / (omega_n * a_max), -2.0, 10.0);
  if (options.fit_equilibrium_offset)
    for (std::size_t r = 0; r < records.size(); ++r) add(delta0[r], a_max, -0.5, 0.5);
  for (std::size_t r = 0; r < records.size(); ++r) {
    add(est[r].initial_angle, est[r].amplitude, -0.2, 0.2);
    add(est[r].initial_velocity, omega_n * est[r].amplitude, -1.5, 1.5);
    p.weight.push_back(
        1.0 / (static_cast<double>(records[r].time.size()) * est[r].amplitude * est[r].amplitude));
  }
  DecaySimulator rk4 = [&model, step = td / options.steps_per_period](const PitchDecayParameters& q,
                                                                      double th0, double w0,
                                                                      std::span<const double> t) {
    return simulate_pitch_decay(model, q, th0, w0, t, step);
  };
  p.simulate = options.simulator ? &options.simulator : &rk4;

  // first stage on about three periods (the phase is unambiguous there), then the whole records
  std::vector<double> x(p.base.size(), 0.0);
  for (std::size_t r = 0; r < records.size(); ++r) {
    const auto& t = records[r].time;
    p.used.push_back(static_cast<std::size_t>(
        std::upper_bound(t.begin(), t.end(), est[r].three_periods_time) - t.begin()));
  }
  if (!options.fit_initial_state) {
    // fixed initial states: fit only the shared parameters
    const std::size_t n_shared = state_index(p, 0);
    lo.resize(n_shared);
    hi.resize(n_shared);
    x.resize(n_shared);
    p.base.resize(n_shared);
    p.scale.resize(n_shared);
  }
  minimise(p, x, lo, hi);
  for (std::size_t r = 0; r < records.size(); ++r) p.used[r] = records[r].time.size();
  minimise(p, x, lo, hi);

  // report
  const std::vector<double> phys = physical(p, x.data());
  fit.parameters = parameters_of(p, phys);
  for (std::size_t r = 0; r < records.size(); ++r) {
    fit.equilibrium_offset.push_back(offset_of(p, phys, r));
    fit.static_moment.push_back(fit.stiffness * fit.equilibrium_offset.back());
  }
  const double total = model.inertia + fit.parameters.added_inertia;
  fit.natural_period = two_pi * std::sqrt(total / fit.stiffness);
  fit.damping_ratio = fit.parameters.linear_damping / (2.0 * std::sqrt(fit.stiffness * total));
  std::vector<double> ms;
  misfit(p, phys, &ms);
  for (std::size_t r = 0; r < records.size(); ++r) {
    fit.residual.push_back(std::sqrt(ms[r]) / est[r].amplitude);
    fit.initial_angle.push_back(options.fit_initial_state ? phys[state_index(p, r)]
                                                          : records[r].theta.front());
    fit.initial_velocity.push_back(options.fit_initial_state ? phys[state_index(p, r) + 1] : 0.0);
  }
  fit.evaluations = p.evaluations;
  fit.algorithm = "NLopt LN_BOBYQA (3-period stage, then whole records)";
  return fit;
}

}  // namespace wec::calibration
