#include "calibration/calibrate.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "calibration/calibration_error.hpp"
#include "calibration/device_file_writer.hpp"
#include "calibration/scene_edit.hpp"

namespace wec::calibration {

namespace {

constexpr double pi = std::numbers::pi;

const ObtainedRun* run_named(const std::vector<ObtainedRun>& runs, const std::string& name) {
  for (const auto& r : runs)
    if (r.planned->name == name) return &r;
  return nullptr;
}

// The samples of a record at or after t0.
DecayRecord decay_record(const ObtainedRun& o, const CalibrationPlan& plan) {
  DecayRecord d;
  d.name = o.planned->name;
  const auto& th = o.record.channel(plan.theta_channel);
  for (std::size_t i = 0; i < th.size(); ++i)
    if (o.record.time[i] >= o.planned->start) {
      d.time.push_back(o.record.time[i]);
      d.theta.push_back(th[i]);
    }
  return d;
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : sep) + p;
  return out;
}

}  // namespace

CalibrationResult calibrate(const CalibrationPlan& plan, const std::vector<ObtainedRun>& runs,
                            const BodyModel& body, const std::string& code_version) {
  CalibrationResult res;
  auto problem = [&](std::string s) { res.problems.push_back(std::move(s)); };

  // forced oscillations, one fit per run
  const ForcedOscillationModel forced_model{MeasuredMoment::fluid, body.inertia,
                                            body.hydrostatic_moment};
  for (const auto& o : runs) {
    if (o.planned->kind != RunKind::forced) continue;
    const auto& th = o.record.channel(plan.theta_channel);
    const std::vector<double> m = o.record.sum(plan.moment_channels);
    NamedForcedFit f{o.planned->name, o.planned->period, {}};
    f.fit = fit_forced_oscillation(
        {o.record.time, th, m, 2 * pi / o.planned->period, o.planned->settle}, forced_model);
    if (f.fit.motion_residual > plan.max_motion_residual)
      problem(
          fmt::format("forced '{}': motion residual {:.3g} above {:.3g} (not a sinusoid at "
                      "T = {} s)",
                      f.run, f.fit.motion_residual, plan.max_motion_residual, f.period));
    if (f.fit.moment_residual > plan.max_moment_residual)
      problem(fmt::format("forced '{}': moment residual {:.3g} above {:.3g}", f.run,
                          f.fit.moment_residual, plan.max_moment_residual));
    if (f.fit.drift > 0.1)  // e.g. waves back from the tank walls
      res.warnings.push_back(fmt::format(
          "forced '{}': not stationary, the last projected period's impedance differs from the "
          "first's by {:.0f}% (I_a {:+.4g} kg·m², B {:+.4g} N·m·s/rad)",
          f.run, 100 * f.fit.drift, f.fit.added_inertia_change, f.fit.damping_change));
    res.forced.push_back(f);
  }
  // the added stiffness, when the plan asks: one ΔK over every forced run
  res.added_stiffness_from_forced = plan.added_stiffness == AddedStiffnessSource::forced;
  if (res.added_stiffness_from_forced) {
    std::vector<ForcedOscillationResult> fits;
    for (const auto& f : res.forced) fits.push_back(f.fit);
    res.stiffness = split_added_stiffness(fits);
    if (res.stiffness.residual > plan.max_stiffness_residual)
      problem(fmt::format(
          "added stiffness: the forced runs' in-phase impedance is not A − ΔK/ω² (residual {:.3g} "
          "above calibration.max_stiffness_residual {:.3g}), so ΔK = {:.4g} N·m/rad is not "
          "separable from I_a(ω)",
          res.stiffness.residual, plan.max_stiffness_residual, res.stiffness.added_stiffness));
  }
  const double dk = res.stiffness.added_stiffness;
  // the geometry's equilibrium, about which ΔK acts (as in the ROM)
  const Equilibrium geometric = res.added_stiffness_from_forced
                                    ? find_equilibrium(body.hydrostatic_moment, 0.0)
                                    : Equilibrium{};
  for (auto& f : res.forced) {
    f.added_inertia = f.fit.added_inertia + dk / (f.fit.omega * f.fit.omega);
    if (!(body.inertia + f.added_inertia > 0.0))
      problem(fmt::format(
          "forced '{}': total inertia I + I_a = {:.4g} kg·m² is not positive (the ROM cannot "
          "integrate it; an added stiffness, calibration.added_stiffness = \"forced\", may "
          "be what the in-phase moment is)",
          f.run, body.inertia + f.added_inertia));
  }

  // free decays: B_q for the file (unless the plan takes it from the forced runs), I_a and B at
  // ω_n and the natural period as checks
  const bool bq_from_forced = plan.quadratic_damping == QuadraticDampingSource::forced;
  const bool bq_none = plan.quadratic_damping == QuadraticDampingSource::none;
  res.quadratic_damping_source = plan.quadratic_damping;
  std::vector<DecayRecord> decays;
  for (const auto& o : runs)
    if (o.planned->kind == RunKind::free_decay) {
      decays.push_back(decay_record(o, plan));
      res.decay_runs.push_back(o.planned->name);
    }
  if (!decays.empty()) {
    FreeDecayOptions decay_options;
    if (body.decay_simulator_for) decay_options.simulator = body.decay_simulator_for(dk);
    std::function<double(double)> restoring = body.hydrostatic_moment;
    if (dk != 0.0) {
      restoring = [hs = body.hydrostatic_moment, dk, eq = geometric.angle](double th) {
        return hs(th) - dk * (th - eq);
      };
    }
    res.decay = fit_free_decay(decays, PitchDecayModel{body.inertia, restoring}, decay_options);
    for (std::size_t i = 0; i < decays.size(); ++i)
      if (res.decay.residual[i] > plan.max_decay_residual)
        problem(
            fmt::format("free decay '{}': residual {:.3g} above calibration.max_decay_residual "
                        "{:.3g} (the model does not follow the SPH trajectory)",
                        decays[i].name, res.decay.residual[i], plan.max_decay_residual));
    if (res.decay.parameters.linear_damping < 0)
      problem(fmt::format("free decay: negative linear damping B = {:.4g} N·m·s/rad",
                          res.decay.parameters.linear_damping));
    if (plan.quadratic_damping == QuadraticDampingSource::free_decay &&
        res.decay.parameters.quadratic_damping < 0)
      problem(fmt::format("free decay: negative quadratic damping B_q = {:.4g} N·m·s²/rad²",
                          res.decay.parameters.quadratic_damping));
  }

  double bq = bq_none ? 0.0 : std::max(0.0, res.decay.parameters.quadratic_damping);
  if (bq_from_forced) {
    std::vector<ForcedOscillationResult> fits;
    for (const auto& f : res.forced) fits.push_back(f.fit);
    res.forced_quadratic_damping = pooled_quadratic_damping(fits);
    if (res.forced_quadratic_damping < 0)
      problem(fmt::format(
          "forced oscillation: negative quadratic damping B_q = {:.4g} N·m·s²/rad² (the "
          "equivalent damping falls with amplitude)",
          res.forced_quadratic_damping));
    bq = std::max(0.0, res.forced_quadratic_damping);
  }

  // fixed float: excitation against the incident elevation
  for (const auto& o : runs) {
    if (o.planned->kind != RunKind::fixed) continue;
    const ObtainedRun* found =
        o.planned->incident.empty() ? &o : run_named(runs, o.planned->incident);
    if (!found) {  // only in a preview: a whole plan's runs are all there
      problem(fmt::format("fixed '{}': its incident-wave run '{}' is missing", o.planned->name,
                          o.planned->incident));
      continue;
    }
    const ObtainedRun& inc = *found;
    const std::vector<double> m = o.record.sum(plan.moment_channels);
    const auto& eta = inc.record.channel(plan.elevation_channel);
    const double omega = 2 * pi / o.planned->period;
    const double k = o.planned->gauge_offset != 0.0 ? body.wavenumber(omega) : 0.0;
    NamedExcitationFit f{o.planned->name, inc.planned->name, o.planned->period, {}};
    f.fit = fit_excitation({o.record.time, m, inc.record.time, eta, omega, o.planned->settle,
                            o.planned->end, o.planned->gauge_offset, k});
    if (f.fit.moment_residual > plan.max_moment_residual)
      problem(fmt::format("fixed '{}': moment residual {:.3g} above {:.3g}", f.run,
                          f.fit.moment_residual, plan.max_moment_residual));
    if (f.fit.elevation_residual > plan.max_moment_residual)
      problem(fmt::format("fixed '{}': elevation residual {:.3g} of '{}' above {:.3g}", f.run,
                          f.fit.elevation_residual, f.incident, plan.max_moment_residual));
    res.excitation.push_back(f);
  }

  // the table over ω (ascending), one row per period
  std::set<double> periods;
  for (const auto& f : res.forced) periods.insert(f.period);
  auto& t = res.table;
  for (auto it = periods.rbegin(); it != periods.rend(); ++it) {
    const double T = *it, omega = 2 * pi / T;
    double ia = 0, b = 0;
    int n = 0;
    std::vector<ForcedOscillationResult> at_t;
    for (const auto& f : res.forced)
      if (f.period == T) {
        ia += f.added_inertia;
        b += f.fit.damping - 8.0 / (3.0 * pi) * bq * f.fit.omega * f.fit.amplitude;
        ++n;
        at_t.push_back(f.fit);
      }
    ia /= n;
    b /= n;
    std::complex<double> x = 0.0;
    int nx = 0;
    for (const auto& e : res.excitation)
      if (e.period == T) {
        x += std::polar(e.fit.amplitude, e.fit.phase);
        ++nx;
      }
    if (b < 0)
      problem(fmt::format("negative radiation damping B = {:.4g} N·m·s/rad at T = {} s", b, T));
    if (ia < 0)
      res.warnings.push_back(
          fmt::format("negative added inertia I_a = {:.4g} kg·m² at T = {} s", ia, T));
    if (nx == 0) {  // only in a preview of a plan whose wave runs are not all there
      problem(
          fmt::format("no fixed-float run at T = {} s: no table row (forced runs: I_a = {:.4g} "
                      "kg·m², B = {:.4g} N·m·s/rad)",
                      T, ia, b));
      continue;
    }
    x /= static_cast<double>(nx);
    try {
      res.split.push_back(split_quadratic_damping(at_t));
    } catch (const CalibrationError&) {
      res.split.push_back({std::nan(""), std::nan("")});
    }
    t.omega.push_back(omega);
    t.added_inertia.push_back(ia);
    t.radiation_damping.push_back(b);
    t.excitation_amplitude.push_back(std::abs(x));
    t.excitation_phase.push_back(std::arg(x));
  }
  if (t.omega.size() < 2)
    problem(fmt::format("only {} period(s): a device file needs a table over 2 or more",
                        t.omega.size()));
  t.added_inertia_inf = t.added_inertia.empty() ? 0.0 : t.added_inertia.back();
  if (t.added_inertia_inf < 0)
    problem(
        fmt::format("added inertia at the highest frequency {:.4g} kg·m² is negative, so no "
                    "I_inf can be taken from it",
                    t.added_inertia_inf));
  t.quadratic_damping = bq;
  t.added_stiffness = dk;

  // provenance: every run, its resolution and code version, and every fit's residual
  std::vector<std::string> run_lines;
  for (const auto& o : runs)
    run_lines.push_back(fmt::format("{} ({}, scene {}, dp {} m, dim {}, wec {}, {})",
                                    o.planned->name, to_string(o.planned->kind), o.planned->scene,
                                    o.record.dp, o.record.dim, o.record.version,
                                    o.reused ? "reused" : "run for this calibration"));
  // what each run cost (wall of all its sittings: a resumed run's summary holds the whole); apart
  // from `runs` because a remade run costs differently but must give the same file otherwise
  std::vector<std::string> cost_lines;
  double cpu_hours = 0.0;
  for (const auto& o : runs) {
    const RunRecord& r = o.record;
    if (!std::isfinite(r.wall_seconds) || !std::isfinite(r.threads)) {
      cost_lines.push_back(fmt::format("{}: no summary (killed)", o.planned->name));
      continue;
    }
    cpu_hours += r.wall_seconds * r.threads / 3600.0;
    cost_lines.push_back(
        fmt::format("{}: {} particles, {:g} s simulated, {:.0f} s wall on {:g} "
                    "thread(s)",
                    o.planned->name, r.initial_particles, r.end_time, r.wall_seconds, r.threads));
  }
  auto& p = res.provenance;
  p["runs"] = join(run_lines, "; ");
  p["run_costs"] =
      fmt::format("{}; {:.2f} CPU hours in all (wall × threads, of machines as they were)",
                  join(cost_lines, "; "), cpu_hours);
  p["calibration_code_version"] = code_version;
  p["generated_by"] = fmt::format("wec calibrate {}", plan.file);
  std::vector<std::string> decay_lines;
  for (std::size_t i = 0; i < decays.size(); ++i)
    decay_lines.push_back(fmt::format("{} residual {:.3g}", decays[i].name, res.decay.residual[i]));
  if (!decays.empty()) {
    std::vector<std::string> offsets;
    for (std::size_t i = 0; i < decays.size(); ++i)
      offsets.push_back(fmt::format("{} Δ = {:.6g} rad (M_0 = K Δ = {:.6g} N·m)", decays[i].name,
                                    res.decay.equilibrium_offset[i], res.decay.static_moment[i]));
    p["equilibrium_offset"] = fmt::format(
        "SPH free decay fit: each SPH decay oscillates about θ_eq + Δ (θ_eq = {:.6g} rad from the "
        "ROM's hydrostatics, K = {:.6g} N·m/rad{}): {}. A particle-model artefact (the DBC gap, "
        "docs/CALIBRATION.md), fitted so as not to bias the damping, and not carried into the ROM",
        res.decay.equilibrium_angle, res.decay.stiffness, dk != 0.0 ? " with ΔK" : "",
        join(offsets, "; "));
  }
  const std::string decay_text =
      decays.empty()
          ? "no free decays in the plan"
          : fmt::format(
                "SPH free decay, whole-trajectory least squares ({}) of (I + I_a) ψ'' = "
                "M_hs(ψ) − B ψ' − B_q ψ'|ψ'|, θ = Δ + ψ, with the ROM's hydrostatics: "
                "B_q = {:.6g}, and at the natural frequency I_a = {:.6g} kg·m², "
                "B = {:.6g} N·m·s/rad, natural period {:.4f} s, damping ratio {:.4f}; runs: {}",
                res.decay.algorithm, res.decay.parameters.quadratic_damping,
                res.decay.parameters.added_inertia, res.decay.parameters.linear_damping,
                res.decay.natural_period, res.decay.damping_ratio, join(decay_lines, ", "));
  p["quadratic_damping"] =
      bq_none ? fmt::format(
                    "none (calibration.quadratic_damping = \"none\"): B_q = 0, so "
                    "radiation_damping is each period's equivalent linear damping B_eq, mean "
                    "over the amplitudes; free decays (checks, not used): {}",
                    decay_text)
      : bq_from_forced
          ? fmt::format(
                "SPH forced oscillation at two or more amplitudes per period (calibration."
                "quadratic_damping = \"forced\"): least squares of B_eq(ω, θa) = B(ω) + (8/3π) "
                "B_q ω θa with one B_q over all periods, B_q = {:.6g} N·m·s²/rad²; free decays "
                "(checks, not used for B_q): {}",
                res.forced_quadratic_damping, decay_text)
          : decay_text;
  std::vector<std::string> forced_lines;
  for (const auto& f : res.forced)
    forced_lines.push_back(fmt::format(
        "{} (T {} s, θa {:.4f} rad, −Re(R1/Θ)/ω² {:.5g}, I_a {:.5g}, B_eq {:.5g}, moment residual "
        "{:.3g}, motion residual {:.3g}, last period less first: I_a {:+.4g}, B {:+.4g})",
        f.run, f.period, f.fit.amplitude, f.fit.added_inertia, f.added_inertia, f.fit.damping,
        f.fit.moment_residual, f.fit.motion_residual, f.fit.added_inertia_change,
        f.fit.damping_change));
  p["added_inertia"] = fmt::format(
      "SPH forced oscillation, Fourier projection of the fluid + gravity moment less the ROM's "
      "hydrostatics: I_a(ω) = −Re(R1/Θ)/ω²{}, mean over the amplitudes; added_inertia_inf is the "
      "value at the highest tabulated ω (an approximation: no higher frequency was run); runs: {}",
      res.added_stiffness_from_forced ? " + ΔK/ω² with the ΔK of added_stiffness" : "",
      join(forced_lines, "; "));
  if (res.added_stiffness_from_forced)
    p["added_stiffness"] = fmt::format(
        "SPH forced oscillation (calibration.added_stiffness = \"forced\"): least squares of "
        "−Re(R1/Θ)/ω² = A − ΔK/ω² over every forced run, ΔK = {:.6g} N·m/rad, A = {:.6g} kg·m², "
        "residual {:.3g} (RMS misfit / A); the hydrostatic stiffness of the geometry is {:.6g} "
        "N·m/rad. The particle float's in-phase moment grows like a spring beyond the "
        "geometry's (docs/CALIBRATION.md); ROM restoring moment M_hs(θ) − ΔK (θ − θ_eq)",
        res.stiffness.added_stiffness, res.stiffness.added_inertia, res.stiffness.residual,
        geometric.stiffness);
  p["radiation_damping"] = fmt::format(
      "SPH forced oscillation as for added_inertia: B(ω) = Im(R1/Θ)/ω less the Lorentz-equivalent "
      "quadratic damping (8/3π) B_q ω θa with the B_q of quadratic_damping, mean over the "
      "amplitudes; runs as listed under added_inertia");
  std::vector<std::string> exc_lines;
  for (const auto& e : res.excitation)
    exc_lines.push_back(fmt::format(
        "{} (T {} s, incident elevation from '{}', a {:.4g} m, |X| {:.5g}, phase {:.4f}, moment "
        "residual {:.3g}, elevation residual {:.3g}, |M2|/|M1| {:.3g})",
        e.run, e.period, e.incident, e.fit.wave_amplitude, e.fit.amplitude, e.fit.phase,
        e.fit.moment_residual, e.fit.elevation_residual, e.fit.second_harmonic_ratio));
  p["excitation"] = fmt::format(
      "SPH fixed float in regular waves: X = M1/η1, first harmonics of the fluid + gravity moment "
      "and of the incident elevation at the float; runs: {}",
      join(exc_lines, "; "));
  if (!res.problems.empty()) p["problems"] = join(res.problems, "; ");
  if (!res.warnings.empty()) p["warnings"] = join(res.warnings, "; ");
  return res;
}

std::string calibration_summary(const CalibrationResult& r) {
  std::ostringstream s;
  const auto& d = r.decay;
  if (r.decay_runs.empty())
    s << "free decay: none in the plan\n";
  else
    s << fmt::format(
        "free decay ({} runs): natural period {:.4f} s, I_a(ω_n) {:.5g} kg·m², "
        "B(ω_n) {:.5g} N·m·s/rad, B_q {:.5g} N·m·s²/rad², ζ {:.4f}, {} evaluations; "
        "θ_eq {:.5g} rad, K {:.5g} N·m/rad (the ROM's hydrostatics{})\n",
        r.decay_runs.size(), d.natural_period, d.parameters.added_inertia,
        d.parameters.linear_damping, d.parameters.quadratic_damping, d.damping_ratio, d.evaluations,
        d.equilibrium_angle, d.stiffness, r.stiffness.added_stiffness != 0.0 ? " + ΔK" : "");
  for (std::size_t i = 0; i < r.decay_runs.size(); ++i)
    s << fmt::format("  {:<24} residual {:.3g}, equilibrium offset Δ {:.5g} rad (M_0 {:.5g} N·m)\n",
                     r.decay_runs[i], d.residual[i], d.equilibrium_offset[i], d.static_moment[i]);
  s << "forced oscillation:\n";
  for (const auto& f : r.forced)
    s << fmt::format(
        "  {:<24} T {:6.3f} s  θa {:.4f} rad  I_a {:10.5g}  B_eq {:10.5g}  "
        "residuals moment {:.3g} motion {:.3g}  drift {:.2f}{}\n",
        f.run, f.period, f.fit.amplitude, f.added_inertia, f.fit.damping, f.fit.moment_residual,
        f.fit.motion_residual, f.fit.drift,
        r.added_stiffness_from_forced ? fmt::format("  (−Re Z/ω² {:.5g})", f.fit.added_inertia)
                                      : "");
  if (r.added_stiffness_from_forced)
    s << fmt::format(
        "added stiffness ΔK {:.5g} N·m/rad (band-constant A {:.5g} kg·m², residual {:.3g}): "
        "I_a = −Re Z/ω² + ΔK/ω²\n",
        r.stiffness.added_stiffness, r.stiffness.added_inertia, r.stiffness.residual);
  s << "fixed float:\n";
  for (const auto& e : r.excitation)
    s << fmt::format(
        "  {:<24} T {:6.3f} s  a {:.4g} m  |X| {:10.5g}  phase {:7.4f}  residuals "
        "moment {:.3g} elevation {:.3g}\n",
        e.run, e.period, e.fit.wave_amplitude, e.fit.amplitude, e.fit.phase, e.fit.moment_residual,
        e.fit.elevation_residual);
  s << fmt::format("quadratic damping B_q for the file: {:.5g} N·m·s²/rad² ({})\n",
                   r.table.quadratic_damping,
                   r.quadratic_damping_source == QuadraticDampingSource::forced
                       ? "pooled over the forced runs' amplitudes"
                   : r.quadratic_damping_source == QuadraticDampingSource::none
                       ? "none: B is the amplitude-mean equivalent linear damping"
                       : "from the free decays");
  s << "table:\n  omega      I_a         B          |X|        phase    (B, B_q from amplitudes)\n";
  const auto& t = r.table;
  for (std::size_t i = 0; i < t.omega.size(); ++i)
    s << fmt::format("  {:<9.4f}  {:<10.5g}  {:<10.5g} {:<10.5g} {:<8.4f} ({:.4g}, {:.4g})\n",
                     t.omega[i], t.added_inertia[i], t.radiation_damping[i],
                     t.excitation_amplitude[i], t.excitation_phase[i], r.split[i].linear,
                     r.split[i].quadratic);
  for (const auto& w : r.warnings) s << "warning: " << w << "\n";
  for (const auto& p : r.problems) s << "POOR FIT: " << p << "\n";
  return s.str();
}

std::string calibrated_device_text(const CalibrationPlan& plan, const CalibrationResult& result,
                                   const std::string& command, const std::string& code_version,
                                   const std::string& executor) {
  auto read_text = [](const std::string& file) {
    std::ifstream in(file);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  std::vector<std::string> header{
      fmt::format("Calibrated from SPH by `{}` (wec {}).", command, code_version),
      "Regenerate with that command; [provenance] lists every run, its resolution and each "
      "fit's residual.",
      "The [device], [water], [pto] and [model] tables are copied from " + plan.device + "."};
  if (!result.problems.empty()) header.push_back("POOR FITS ACCEPTED: see provenance.problems");
  auto prov = result.provenance;
  prov["calibration_plan"] = read_text(plan.file);
  prov["executor"] = executor;
  if (!plan.device_edits.empty())
    header.push_back("Starting device file edited by the plan's device_set: " +
                     fmt::format("{}", fmt::join(plan.device_edits, "; ")));
  const std::string base = plan.device_edits.empty()
                               ? read_text(plan.device)
                               : edited_scene_text(plan.device, plan.device_edits);
  return device_file_text(base, result.table, prov, header);
}

}  // namespace wec::calibration
