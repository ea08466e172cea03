#include "rom/power.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "common/input/parameter_dictionary.hpp"
#include "rom/frequency_domain.hpp"
#include "rom/runge_kutta.hpp"

namespace wec::rom {

namespace {
// to t, not past stop (the window's start, then its end): the explicit integrator lands on stop
// and interpolates the samples between its steps; CVODE interpolates both, as before
void advance(CvodeIntegrator& cv, double t, double /*stop*/) {
  cv.advance(t);
}
void advance(RungeKuttaIntegrator& rk, double t, double stop) {
  rk.advance(t, stop);
}

template <class Integrator>
PitchRecord integrate(const PitchModel& model, const Schedule& s, Integrator& cv) {
  const std::vector<double> y0 = model.initial_state();
  cv.start(0.0, y0);
  PitchRecord out;
  auto record = [&](double t) {
    const double* y = cv.dynamic_state().data();
    out.series.t.push_back(t);
    out.series.theta.push_back(y[0]);
    out.series.omega.push_back(y[1]);
    out.series.eta.push_back(model.excitation().elevation(t));
    out.series.excitation.push_back(model.excitation().moment(t));
    out.series.power.push_back(model.absorbed_power(y));
  };
  // march in check_dt steps: record the series, and θ extremes inside the window
  const double dt = s.check_dt > 0 ? s.check_dt : (s.t_end - s.average_from) / 200;
  if (s.record) record(0.0);
  std::vector<double> at_start;
  double t = 0.0;
  out.theta_min = std::numeric_limits<double>::infinity();
  out.theta_max = -std::numeric_limits<double>::infinity();
  const long n = static_cast<long>(std::ceil(s.t_end / dt - 1e-9));
  bool started = s.average_from <= 0;
  if (started) at_start = y0;
  double sum_phi2 = 0, sum_f2 = 0, sum_x2 = 0;
  long samples = 0;
  for (long i = 1; i <= n; ++i) {
    double next = std::min(s.t_end, static_cast<double>(i) * dt);
    if (!started && next >= s.average_from) {
      // stop exactly at the window start
      advance(cv, s.average_from, s.average_from);
      at_start.assign(cv.state().begin(), cv.state().end());
      started = true;
    }
    advance(cv, next, started ? s.t_end : s.average_from);
    t = next;
    if (s.record) record(t);
    if (std::abs(cv.dynamic_state()[0] - model.theta_eq()) > s.runaway_excursion) {
      out.runaway = true;
      break;
    }
    if (started) {
      const double* y = cv.dynamic_state().data();
      out.theta_min = std::min(out.theta_min, y[0]);
      out.theta_max = std::max(out.theta_max, y[0]);
      const double f = model.pto_force(y), x = model.pto_stroke(y), phi = y[0] - model.theta_eq();
      out.force_max = std::max(out.force_max, std::abs(f));
      out.stroke_max = std::max(out.stroke_max, std::abs(x));
      sum_phi2 += phi * phi;
      sum_f2 += f * f;
      sum_x2 += x * x;
      ++samples;
    }
  }
  const auto y = cv.state();
  out.steps = cv.steps();
  if (out.runaway) {  // no mean: the excursion and the PTO at the stop, for the limits
    const double phi = y[0] - model.theta_eq();
    out.theta_min = std::min(out.theta_min, y[0]);
    out.theta_max = std::max(out.theta_max, y[0]);
    out.amplitude = out.pitch_rms = std::abs(phi);
    out.force_max = out.force_rms = std::abs(model.pto_force(y.data()));
    out.stroke_max = out.stroke_rms = std::abs(model.pto_stroke(y.data()));
    return out;
  }
  const double span = s.t_end - s.average_from;
  auto mean = [&](PitchModel::Accumulator a) {
    const std::size_t k = model.accumulator(a);
    return (y[k] - at_start[k]) / span;
  };
  out.duration = span;
  out.average_from = s.average_from;
  out.mean_power = mean(PitchModel::kPtoWork);
  out.excitation_power = mean(PitchModel::kExcitationWork);
  out.radiated_power = mean(PitchModel::kRadiationWork);
  out.viscous_power = mean(PitchModel::kViscousWork);
  out.supplied_power = mean(PitchModel::kPtoSupplied);
  if (samples > 0) {
    out.pitch_rms = std::sqrt(sum_phi2 / static_cast<double>(samples));
    out.force_rms = std::sqrt(sum_f2 / static_cast<double>(samples));
    out.stroke_rms = std::sqrt(sum_x2 / static_cast<double>(samples));
  }
  const double c = 2 * mean(PitchModel::kFourierCos);    // A cos p
  const double sn = -2 * mean(PitchModel::kFourierSin);  // A sin p
  out.amplitude = std::hypot(c, sn);
  out.phase = std::atan2(sn, c);
  out.steps = cv.steps();
  return out;
}
}  // namespace

bool uses_runge_kutta(const PitchModel& model, const Tolerances& tol) {
  using M = Tolerances::Method;
  return tol.method == M::RungeKutta ||
         (tol.method == M::Auto && model.fastest_rate() <= tol.explicit_rate_limit);
}

PitchRecord simulate(const PitchModel& model, const Schedule& s, const Tolerances& tol) {
  if (uses_runge_kutta(model, tol)) {
    RungeKuttaIntegrator rk(model, tol);
    return integrate(model, s, rk);
  }
  CvodeIntegrator cv(model, tol);
  return integrate(model, s, cv);
}

CaptureWidth capture_width_regular(double P, double D, double H, double T, const Water& w) {
  CaptureWidth c;
  c.incident_deep = waves::incident_power_deep(H, T, w.density, w.gravity);
  c.incident_finite = waves::incident_power(H, T, w.depth, w.density, w.gravity);
  c.cwr_deep = P / (D * c.incident_deep);
  c.cwr_finite = P / (D * c.incident_finite);
  return c;
}

CaptureWidth capture_width_irregular(double P, double D,
                                     const std::vector<waves::WaveComponent>& components,
                                     const Water& w) {
  CaptureWidth c{0, 0, 0, 0};
  for (const auto& k : components) {
    const double e = w.density * w.gravity * 0.5 * k.amplitude * k.amplitude;  // J/m²
    c.incident_deep += e * w.gravity / (2 * k.omega);
    // c_g = ω/(2k) (1 + 2kh / sinh 2kh) with the component's own k (as RegularWave computes it,
    // without solving the dispersion relation again)
    const double kh = k.k * w.depth;
    const double ratio = !std::isfinite(kh) || kh > 350.0 ? 0.0 : 2.0 * kh / std::sinh(2.0 * kh);
    c.incident_finite += e * 0.5 * k.omega / k.k * (1.0 + ratio);
  }
  c.cwr_deep = P / (D * c.incident_deep);
  c.cwr_finite = P / (D * c.incident_finite);
  return c;
}

namespace {
void check_wave(double H, double T, const Device& device, bool allow, const char* hname,
                const char* tname) {
  if (!(H > 0) || !std::isfinite(H))
    throw input::InputError(fmt::format("{} {}: wave height must be positive", hname, H));
  if (!(T > 0) || !std::isfinite(T))
    throw input::InputError(fmt::format("{} {}: wave period must be positive", tname, T));
  try {
    waves::check_breaking(H, T, device.water.depth, allow);
  } catch (const std::exception& e) {
    throw input::InputError(fmt::format(
        "{} {:g} m at {} {:g} s (water.depth {:g} m): {} (pass --allow-breaking to insist)", hname,
        H, tname, T, device.water.depth, e.what()));
  }
  const double w = 2 * std::numbers::pi / T;
  const auto& om = device.hydro.omega;
  if (!device.hydro.covers(w))
    throw input::InputError(fmt::format(
        "{} {:g} s: wave frequency {:.4g} rad/s is outside the device's hydrodynamics.omega "
        "table [{:.4g}, {:.4g}] rad/s ({})",
        tname, T, w, om.front(), om.back(), device.source));
}
}  // namespace

bool uses_frequency_domain(const Device& device, const Fidelity& f, bool time_domain) {
  return !time_domain && !f.nonlinear_hydrostatics && !f.radiation_memory &&
         !f.nonlinear_froude_krylov && device.hydro.quadratic_damping == 0.0;
}

namespace {
ControlResponse regular_response(const PitchRecord& s, double theta_eq) {
  ControlResponse r;
  r.runaway = s.runaway;
  r.mean_power = s.mean_power;
  r.supplied_power = s.supplied_power;
  r.pitch_up = s.theta_max - theta_eq;
  r.pitch_down = theta_eq - s.theta_min;
  r.force = s.force_max;
  r.stroke = s.stroke_max;
  return r;
}

ControlResponse irregular_response(const PitchRecord& s) {
  ControlResponse r;
  r.runaway = s.runaway;
  r.mean_power = s.mean_power;
  r.supplied_power = s.supplied_power;
  r.pitch_up = r.pitch_down = 2 * s.pitch_rms;
  r.force = 2 * s.force_rms;
  r.stroke = 2 * s.stroke_rms;
  return r;
}
}  // namespace

RegularPowerProblem::RegularPowerProblem(const Device& device, const Fidelity& fidelity, double H,
                                         double T, const RegularOptions& options,
                                         std::shared_ptr<const RadiationStateSpace> memory)
    : device_(device), H_(H), T_(T), options_(options) {
  check_wave(H, T, device, options.allow_breaking, "--H", "--T");
  const double w = 2 * std::numbers::pi / T;
  linear_ = linearise(device, w);
  model_ = std::make_unique<PitchModel>(
      device, fidelity, Excitation::regular(device.hydro, H, T, options.ramp_periods * T),
      std::move(memory));
  schedule_.average_from = (options.ramp_periods + options.transient_periods) * T;
  schedule_.t_end = schedule_.average_from + options.periods * T;
  schedule_.check_dt = T / std::max(1, options.samples_per_period);
  schedule_.record = options.record;
  tol_ = options.tol;
  if (tol_.max_step <= 0) tol_.max_step = T / 10;
  frequency_domain_ = uses_frequency_domain(device, fidelity, options.time_domain);
}

Schedule RegularPowerProblem::schedule(double C) const {
  const auto& l = linear_;
  const double sigma =
      (l.damping + std::max(C, 0.0) * l.lever * l.lever) / (2 * (l.inertia + l.added_inertia));
  double transient = options_.transient_periods * T_;
  if (sigma > 0) transient = std::max(transient, std::log(1 / options_.transient_decay) / sigma);
  transient = std::min(transient,
                       std::max(options_.transient_periods, options_.max_transient_periods) * T_);
  transient = T_ * std::ceil(transient / T_ - 1e-9);  // whole periods
  Schedule s = schedule_;
  s.average_from = options_.ramp_periods * T_ + transient;
  s.t_end = s.average_from + options_.periods * T_;
  return s;
}

PitchRecord RegularPowerProblem::run(double C) const {
  return run(Control{C, device_.pto.stiffness});
}

PitchRecord RegularPowerProblem::run(const Control& u) const {
  ++evaluations_;
  PitchModel& m = *model_;
  m.set_damping(u.C);
  m.set_pto_stiffness(u.K_pto);
  return simulate(m, schedule(u.C), tol_);
}

ControlResponse RegularPowerProblem::evaluate(const Control& u) const {
  if (!frequency_domain_) return regular_response(run(u), model_->theta_eq());
  ++evaluations_;
  return frequency_domain_response(linear_, model_->excitation().moment_harmonics(), Sea::Regular,
                                   u);
}

CaptureWidth RegularPowerProblem::capture_width(double P) const {
  return capture_width_regular(P, device_.diameter(), H_, T_, device_.water);
}

std::vector<waves::WaveComponent> IrregularPowerProblem::sea_components(const Device& device,
                                                                        double Hs, double Tp,
                                                                        const IrregularOptions& o) {
  if (!(o.record_periods >= 1) || !(o.ramp_periods >= 0))
    throw input::InputError("irregular record: record_periods must be >= 1, ramp_periods >= 0");
  const double total = (o.ramp_periods + o.record_periods) * Tp;
  // equal-width bins over [0.5, 4] ωp: the sea repeats after 2π/Δω = n Tp / 3.5
  const double band = waves::irregular_band_high - waves::irregular_band_low;
  const int n = o.components > 0
                    ? o.components
                    : std::max(64, static_cast<int>(std::ceil(1.05 * band * total / Tp)));
  return waves::irregular_sea(Hs, Tp, o.gamma, device.water.depth, n, o.seed, device.water.gravity);
}

namespace {
// The excitation's grid: to a period past the record, for the highest component (4 ωp) ω dt =
// 0.25, cubic error < 1e-3 of that (tiny) component, < 1e-5 near the peak.
struct Tabulation {
  double t_end, dt;
};
Tabulation excitation_grid(double Tp, const IrregularOptions& o) {
  const double wp = 2 * std::numbers::pi / Tp;
  return {(o.ramp_periods + o.record_periods) * Tp + Tp, 0.25 / (waves::irregular_band_high * wp)};
}
bool needs_elevation(const Fidelity& f, const IrregularOptions& o) {
  return f.nonlinear_froude_krylov || o.record;
}
}  // namespace

std::shared_ptr<const IrregularPowerProblem::UnitSea> IrregularPowerProblem::unit_sea(
    const Device& device, double Tp, const IrregularOptions& o, const Fidelity& fidelity) {
  auto u = std::make_shared<UnitSea>();
  u->components = sea_components(device, 1.0, Tp, o);
  u->linear = linearise(device, 2 * std::numbers::pi / Tp);
  u->excitation = Excitation::irregular(device.hydro, u->components,
                                        device.geometry.sphere_centre.x(), o.ramp_periods * Tp);
  if (!uses_frequency_domain(device, fidelity, o.time_domain)) {
    const Tabulation g = excitation_grid(Tp, o);
    u->excitation.tabulate(g.t_end, g.dt, needs_elevation(fidelity, o));
  }
  u->representative = linearise(device, u->excitation.representative_omega());
  u->incident = capture_width_irregular(0.0, device.diameter(), u->components, device.water);
  return u;
}

IrregularPowerProblem::IrregularPowerProblem(const Device& device, const Fidelity& fidelity,
                                             double Hs, double Tp, const IrregularOptions& o,
                                             std::shared_ptr<const RadiationStateSpace> memory)
    : IrregularPowerProblem(device, fidelity, Hs, Tp,
                            (check_wave(Hs, Tp, device, o.allow_breaking, "--Hs", "--Tp"),
                             unit_sea(device, Tp, o, fidelity)),
                            o, std::move(memory)) {}

IrregularPowerProblem::IrregularPowerProblem(const Device& device, const Fidelity& fidelity,
                                             double Hs, double Tp,
                                             std::shared_ptr<const UnitSea> unit,
                                             const IrregularOptions& o,
                                             std::shared_ptr<const RadiationStateSpace> memory)
    : device_(device),
      fidelity_(fidelity),
      Hs_(Hs),
      Tp_(Tp),
      options_(o),
      unit_(std::move(unit)),
      memory_(std::move(memory)) {
  check_wave(Hs, Tp, device, o.allow_breaking, "--Hs", "--Tp");
  if (!(o.record_periods >= 1) || !(o.ramp_periods >= 0))
    throw input::InputError("irregular record: record_periods must be >= 1, ramp_periods >= 0");
  const double total = (o.ramp_periods + o.record_periods) * Tp;
  components_ = unit_->components;
  for (auto& c : components_) c.amplitude *= Hs;
  linear_ = unit_->linear;
  excitation_ = unit_->excitation.scaled(Hs);
  representative_ = unit_->representative;
  const Tabulation g = excitation_grid(Tp, o);
  tabulate_to_ = g.t_end;
  tabulate_dt_ = g.dt;
  schedule_.average_from = o.ramp_periods * Tp;
  schedule_.t_end = total;
  schedule_.check_dt = Tp / std::max(1, o.samples_per_period);
  schedule_.record = o.record;
  tol_ = o.tol;
  if (tol_.max_step <= 0) tol_.max_step = Tp / 10;
  frequency_domain_ = uses_frequency_domain(device, fidelity, o.time_domain);
  if (!frequency_domain_) model();  // build (and tabulate) now, as the problem is shared
}

const PitchModel& IrregularPowerProblem::model() const {
  if (!model_) {
    Excitation e = excitation_;  // tabulated by the unit sea unless it was made for another level
    const bool elevation = needs_elevation(fidelity_, options_);
    if (!e.tabulated() || (elevation && !e.elevation_tabulated()))
      e.tabulate(tabulate_to_, tabulate_dt_, elevation);
    model_ = std::make_unique<PitchModel>(device_, fidelity_, std::move(e), memory_);
  }
  return *model_;
}

PitchRecord IrregularPowerProblem::run(double C) const {
  return run(Control{C, device_.pto.stiffness});
}

PitchRecord IrregularPowerProblem::run(const Control& u) const {
  model();
  ++evaluations_;
  model_->set_damping(u.C);
  model_->set_pto_stiffness(u.K_pto);
  return simulate(*model_, schedule_, tol_);
}

ControlResponse IrregularPowerProblem::evaluate(const Control& u) const {
  if (!frequency_domain_) return irregular_response(run(u));
  ++evaluations_;
  return frequency_domain_response(representative_, excitation_.moment_harmonics(), Sea::Irregular,
                                   u);
}

CaptureWidth IrregularPowerProblem::capture_width(double P) const {
  // the unit sea's incident power times Hs² (capture_width_irregular of components_)
  CaptureWidth c = unit_->incident;
  c.incident_deep *= Hs_ * Hs_;
  c.incident_finite *= Hs_ * Hs_;
  c.cwr_deep = P / (device_.diameter() * c.incident_deep);
  c.cwr_finite = P / (device_.diameter() * c.incident_finite);
  return c;
}

namespace {
template <class Problem, class Options>
void seed(const Problem& p, ControlOptions& co, Options o, double H, double T) {
  if (co.kind != ControlKind::DampingStiffness || p.frequency_domain()) return;
  Device d = p.device();
  d.hydro.quadratic_damping = 0.0;
  o.time_domain = false;
  o.record = false;
  const Problem fd(d, Fidelity::parse("linear"), H, T, o);
  const ControlOptimum s = optimise_control([&](const Control& u) { return fd.evaluate(u); }, co);
  co.start = s.u;
  co.coarse_scan = false;
}
}  // namespace

void seed_from_frequency_domain(const RegularPowerProblem& p, ControlOptions& co) {
  seed(p, co, p.options(), p.H(), p.T());
}

void seed_from_frequency_domain(const IrregularPowerProblem& p, ControlOptions& co) {
  seed(p, co, p.options(), p.Hs(), p.Tp());
}

}  // namespace wec::rom
