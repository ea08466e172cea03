// `wec study accuracy`: what accuracy costs in time.
//  (a) SPH resolution study at three or more dp: the free decay's damped period and damping
//      ratio (from its first extrema, common/analysis/decay_extrema) and the wave height at the
//      float position (first harmonic of a gauge in the empty tank; `--no-wave` leaves it out);
//      error against the finest dp, against theory (the device file's linear natural period and
//      radiation damping; the paddle's target height) and against the Richardson limit dp -> 0
//      of the finest three (calibration/convergence), with each run's wall time and CPU hours;
//      with `--forced-scene`, also the forced pitch in still water at one period (at the
//      `--forced-dp` spacings): the apparent added inertia and equivalent damping
//      (calibration/forced_oscillation, as `wec calibrate` fits them) and the linear optimum
//      damping at that period, C_opt = |Z(ω)| / r² (rom/linear_theory), which needs no wave run;
//      with `--plan`, also a whole calibration plan made at each `--plan-dp` (its runs in
//      RUNS/plan_dpX, its device file OUT/device_dpX.toml): I_a, B, |X| at `--plan-T` from the
//      calibrated table and the ROM's C_opt and P_opt at `--plan-H`, `--plan-T` (the device's
//      fidelity), the answer the tool gives at that resolution;
//  (b) ROM fidelity levels against SPH spot-checks (`wec spotcheck` results): error in mean
//      power and time per evaluation.
// Writes OUT/resolution.csv, OUT/fidelity.csv, OUT/ACCURACY.md and its figure
// (tools/plot_accuracy.py); --doc FILE copies the markdown there and the PNG beside it, named
// after it (docs/ACCURACY_3D.md -> docs/accuracy_3d.png).
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "calibration/calibrate.hpp"
#include "calibration/calibration_error.hpp"
#include "calibration/calibration_plan.hpp"
#include "calibration/convergence.hpp"
#include "calibration/device_body_model.hpp"
#include "calibration/device_file_writer.hpp"
#include "calibration/forced_oscillation.hpp"
#include "calibration/free_decay_fit.hpp"
#include "calibration/pitch_decay_model.hpp"
#include "calibration/run_store.hpp"
#include "calibration/scene_edit.hpp"
#include "calibration/wave_height.hpp"
#include "common/analysis/decay_extrema.hpp"
#include "common/input/parameter_dictionary.hpp"
#include "rom/device_file.hpp"
#include "rom/linear_theory.hpp"
#include "rom/optimise.hpp"
#include "rom/power.hpp"
#include "sph/version.hpp"
#include "tools/wec/child_stop.hpp"
#include "tools/wec/commands.hpp"
#include "tools/wec/executor.hpp"
#include "tools/wec/list_option.hpp"
#include "tools/wec/wave_maker.hpp"

namespace wec::cli {

namespace {

namespace fs = std::filesystem;
using calibration::RunRecord;

struct StudyOptions {
  std::string device = "cases/wavestar_2d.linear-theory.toml";
  std::string decay_scene = "cases/wavestar_decay_2d.toml";
  std::string wave_scene = "cases/wave_tank_2d.toml";
  std::vector<double> dps{0.2, 0.14, 0.1};
  std::vector<std::string> decay_sets, wave_sets, spotchecks;
  // forced pitch about the hinge in still water at one period (none without a scene)
  std::string forced_scene;
  std::vector<std::string> forced_sets;
  std::vector<double> forced_dps;  // empty: those of --dp
  double forced_T = 2.8, forced_amplitude = 0.1;
  int forced_settle_periods = 2, forced_periods = 2;
  double reference_c_opt = std::nan("");  // a published optimum damping (the seed's 2e4 N·s/m)
  // a calibration plan made at each of `plan_dps`, and its ROM's optimum in a regular wave
  std::string plan;
  std::vector<double> plan_dps;  // empty: those of --dp
  double plan_H = 0.25, plan_T = 2.8;
  double decay_end = 5.0, wave_end = 12.0, H = 0.1, T = 2.0;
  std::string gauge = "eta_5", paddle = "paddle", body = "float";
  int periods = 3, threads = 1, decay_extrema = 3, jobs = 1;
  double reference_period = std::nan("");  // a measured damped period (the seed's 1.9 s)
  std::string out = "out/accuracy", runs, doc;
  bool no_run = false, skip_sph = false;
  bool no_wave = false;   // the decay study alone (a 3D wave tank at four dp costs days here)
  bool no_decay = false;  // no free-decay runs (a forced or plan study alone)
  ExecutorOptions executor;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Linear interpolation in a table (end values outside).
double interp(const std::vector<double>& x, const std::vector<double>& y, double v) {
  if (v <= x.front()) return y.front();
  if (v >= x.back()) return y.back();
  const auto i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), v) - x.begin());
  const double w = (v - x[i - 1]) / (x[i] - x[i - 1]);
  return (1 - w) * y[i - 1] + w * y[i];
}

// Linear-theory natural period of the device file: 2π sqrt((I + I_a(ω_n))/K), by fixed point.
double theory_period(const rom::Device& d, const calibration::BodyModel& b) {
  const auto eq = calibration::find_equilibrium(b.hydrostatic_moment, 0.0);
  double w = std::sqrt(eq.stiffness / (b.inertia + d.hydro.added_inertia.front()));
  for (int i = 0; i < 50; ++i)
    w = std::sqrt(eq.stiffness / (b.inertia + interp(d.hydro.omega, d.hydro.added_inertia, w)));
  return 2 * std::numbers::pi / w;
}

// Its linear damping ratio at that period: B(ω_n) / (2 (I + I_a(ω_n)) ω_n), radiation alone.
double theory_damping_ratio(const rom::Device& d, const calibration::BodyModel& b, double T) {
  const double w = 2 * std::numbers::pi / T;
  return interp(d.hydro.omega, d.hydro.radiation_damping, w) /
         (2 * (b.inertia + interp(d.hydro.omega, d.hydro.added_inertia, w)) * w);
}

// The ROM's optimum damping and power of a device in a regular wave, at the device's fidelity
// (the default bracket of `wec optimise`: around the linear closed form).
rom::Optimum regular_optimum(const rom::Device& d, double H, double T) {
  const rom::RegularPowerProblem p(d, rom::Fidelity::parse(d.fidelity), H, T);
  rom::OptimiseOptions opt;
  opt.centre = rom::linear_optimal_damping(p.linear());
  return rom::optimise_damping([&](double C) { return p.power(C); }, opt);
}

struct Level {
  double dp = 0, value = 0, wall = 0, rate = 0, cpu_hours = 0;
  std::size_t particles = 0;
  double residual = 0;  // fit residual (decay) or unexplained share (wave)
  bool reused = false;
};

std::string dp_tag(double dp) {
  return fmt::format("dp{:g}", dp);
}

// The run `name` of the study: its scene file (written when it changed) and folder.
calibration::RunRequest study_run(const std::string& runs, const std::string& name,
                                  const std::string& scene, const std::vector<std::string>& edits) {
  const std::string file = (fs::path(runs) / "scenes" / (name + ".toml")).string();
  calibration::write_if_changed(file, calibration::edited_scene_text(scene, edits));
  return {"'" + name + "'", file, (fs::path(runs) / name).string()};
}

Level level_of(const calibration::RunOutcome& run, double dp) {
  Level l;
  l.dp = dp;
  l.wall = run.record.wall_seconds;
  l.rate = run.record.particle_steps_per_second;
  l.cpu_hours = run.record.wall_seconds * run.record.threads / 3600.0;
  l.particles = run.record.initial_particles;
  l.reused = run.reused;
  return l;
}

struct FidelityRow {
  std::string spotcheck, level;
  double H = 0, T = 0, C = 0, factor = 0, P_rom = 0, P_sph = 0, seconds_per_eval = 0, dp = 0;
  double H_asked = 0;  // the spot-check's asked H when the ROM ran in the delivered one (H)
};

std::vector<FidelityRow> fidelity_study(const std::string& file) {
  toml::table t;
  try {
    t = toml::parse_file(file);
  } catch (const toml::parse_error& e) {
    throw input::InputError(fmt::format("{}: {}", file, e.description()));
  }
  const std::string device_file = t["device"].value_or(std::string());
  // H: the wave the spot-check compared in (the delivered one with `wec spotcheck --incident`)
  const double H = t["H"].value_or(0.0), T = t["T"].value_or(0.0);
  const double H_asked = t["H_asked"].value_or(H);
  const auto* pts = t["points"].as_array();
  if (device_file.empty() || !(H > 0) || !(T > 0) || !pts)
    throw input::InputError(file + ": not a `wec spotcheck` spotcheck.toml");
  std::vector<std::string> device_sets;
  if (const auto* a = t["device_set"].as_array())
    for (const auto& v : *a) device_sets.push_back(v.value_or(std::string()));
  const rom::Device device = rom::read_device_file(device_file, device_sets);
  std::vector<FidelityRow> rows;
  for (const char* level : {"linear", "nonlinear-hydrostatics", "+radiation-memory",
                            "+radiation-memory+nonlinear-froude-krylov"}) {
    const rom::Fidelity fid = rom::Fidelity::parse(level);
    const rom::RegularPowerProblem problem(device, fid, H, T);
    for (const auto& n : *pts) {
      const auto& p = *n.as_table();
      FidelityRow r{file,
                    fid.name(),
                    H,
                    T,
                    p["C"].value_or(0.0),
                    p["factor"].value_or(0.0),
                    0,
                    p["P_sph"].value_or(0.0),
                    0,
                    p["dp"].value_or(0.0),
                    H_asked};
      const auto t0 = std::chrono::steady_clock::now();
      r.P_rom = problem.power(r.C);
      r.seconds_per_eval = seconds_since(t0);
      rows.push_back(r);
    }
  }
  return rows;
}

std::string fmt_or_dash(double v, const char* f) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(f), v) : std::string("–");
}

// The options as a command line that reproduces this study.
std::string command_line(const StudyOptions& o) {
  auto q = [](const std::string& s) {
    return s.find_first_of(" ;=[]\"") == std::string::npos ? s : "'" + s + "'";
  };
  std::string c = "wec study accuracy --device " + q(o.device);
  if (!o.skip_sph) {
    std::string dps;
    for (double d : o.dps) dps += (dps.empty() ? "" : ",") + fmt::format("{:g}", d);
    if (o.no_decay) {
      c += " --dp " + dps + " --no-decay";
    } else {
      c += fmt::format(" --decay-scene {} --dp {} --decay-end {:g} --decay-extrema {}",
                       q(o.decay_scene), dps, o.decay_end, o.decay_extrema);
      for (const auto& s : o.decay_sets) c += " --decay-set " + q(s);
    }
    if (std::isfinite(o.reference_period))
      c += fmt::format(" --reference-period {:g}", o.reference_period);
    if (o.no_wave) {
      c += " --no-wave";
    } else {
      c += fmt::format(" --wave-scene {} --wave-end {:g} --H {:g} --T {:g} --gauge {} --periods {}",
                       q(o.wave_scene), o.wave_end, o.H, o.T, o.gauge, o.periods);
      for (const auto& s : o.wave_sets) c += " --wave-set " + q(s);
    }
    if (!o.forced_scene.empty()) {
      std::string fdps;
      for (double d : o.forced_dps) fdps += (fdps.empty() ? "" : ",") + fmt::format("{:g}", d);
      c += fmt::format(
          " --forced-scene {} --forced-T {:g} --forced-amplitude {:g} --forced-settle-periods {} "
          "--forced-periods {}",
          q(o.forced_scene), o.forced_T, o.forced_amplitude, o.forced_settle_periods,
          o.forced_periods);
      if (!fdps.empty()) c += " --forced-dp " + fdps;
      for (const auto& s : o.forced_sets) c += " --forced-set " + q(s);
    }
    if (!o.plan.empty()) {
      std::string pdps;
      for (double d : o.plan_dps) pdps += (pdps.empty() ? "" : ",") + fmt::format("{:g}", d);
      c += fmt::format(" --plan {} --plan-H {:g} --plan-T {:g}", q(o.plan), o.plan_H, o.plan_T);
      if (!pdps.empty()) c += " --plan-dp " + pdps;
    }
    if (std::isfinite(o.reference_c_opt))
      c += fmt::format(" --reference-c-opt {:g}", o.reference_c_opt);
  } else {
    c += " --skip-sph";
  }
  for (const auto& s : o.spotchecks) c += " --spotcheck " + q(s);
  c += " --out " + q(o.out);
  if (!o.runs.empty()) c += " --runs " + q(o.runs);
  if (!o.doc.empty()) c += " --doc " + q(o.doc);
  return c;
}

// A resolution study's spacings: three or more different ones (a repeated one would make the
// observed order and the extrapolation divide by zero).
void check_spacings(const std::string& option, const std::vector<double>& dps) {
  std::vector<double> d = dps;
  std::sort(d.begin(), d.end());
  if (std::adjacent_find(d.begin(), d.end()) != d.end())
    throw input::InputError(option +
                            ": a spacing is given twice; a resolution study needs "
                            "three or more different spacings");
  if (d.size() < 3)
    throw input::InputError(option + ": a resolution study needs three or more spacings");
}

int study_accuracy(const StudyOptions& o) {
  if (!o.skip_sph) check_spacings("--dp", o.dps);
  if (!o.forced_scene.empty() && !o.forced_dps.empty()) check_spacings("--forced-dp", o.forced_dps);
  if (!o.plan.empty() && !o.plan_dps.empty()) check_spacings("--plan-dp", o.plan_dps);
  std::vector<double> dps = o.dps;
  std::sort(dps.begin(), dps.end(), std::greater<>());  // coarse to fine
  const std::string runs = o.runs.empty() ? (fs::path(o.out) / "runs").string() : o.runs;
  fs::create_directories(o.out);
  const rom::Device device = rom::read_device_file(o.device);
  const calibration::BodyModel body = calibration::body_model_of(device);
  const double T_theory = theory_period(device, body);
  const double zeta_theory = theory_damping_ratio(device, body, T_theory);
  std::ostringstream md;
  md << "# Accuracy and cost\n\n"
     << "GENERATED by `wec study accuracy` (wec " << wec::version_string()
     << "); every number below is from that run. The command line:\n\n```\n"
     << command_line(o) << "\n```\n\n";

  std::vector<Level> decay, decay_zeta, wave, forced_ia, forced_b, forced_c_opt;
  std::vector<Level> plan_ia, plan_b, plan_x, plan_c, plan_p;
  if (!o.skip_sph) {
    // ---- (a) resolution: free-decay period and wave height at the float ----
    // every run first (side by side, or one Slurm job array), then the analysis; each scene
    // sets its domain.dp, so a run whose scene matches has that dp
    std::vector<calibration::RunRequest> requests;
    const std::vector<double> decay_dps = o.no_decay ? std::vector<double>{} : dps;
    for (double dp : decay_dps) {
      std::vector<std::string> e = o.decay_sets;
      e.push_back(fmt::format("domain.dp={:g}", dp));
      e.push_back(fmt::format("time.end={:g}", o.decay_end));
      requests.push_back(study_run(runs, "decay_" + dp_tag(dp), o.decay_scene, e));
    }
    const toml::table wave_scene = o.no_wave ? toml::table{} : toml::parse_file(o.wave_scene);
    for (double dp : o.no_wave ? std::vector<double>{} : dps) {
      std::vector<std::string> e = o.wave_sets;
      e.push_back(fmt::format("domain.dp={:g}", dp));
      for (auto& m : wave_maker_edits(wave_scene, o.paddle, o.H, o.T)) e.push_back(m);
      e.push_back(fmt::format("time.end={:g}", o.wave_end));
      requests.push_back(study_run(runs, "wave_" + dp_tag(dp), o.wave_scene, e));
    }
    std::vector<double> forced_dps = o.forced_dps.empty() ? dps : o.forced_dps;
    std::sort(forced_dps.begin(), forced_dps.end(), std::greater<>());
    if (o.forced_scene.empty()) forced_dps.clear();
    const double forced_end = (o.forced_settle_periods + o.forced_periods) * o.forced_T;
    for (double dp : forced_dps) {
      std::vector<std::string> e = o.forced_sets;
      e.push_back(fmt::format("domain.dp={:g}", dp));
      const std::string pre = "bodies." + o.body + ".prescribed.";
      e.push_back(fmt::format("{}amplitude={:g}", pre, o.forced_amplitude));
      e.push_back(fmt::format("{}period={:g}", pre, o.forced_T));
      e.push_back(fmt::format("{}ramp_time={:g}", pre, o.forced_T));
      e.push_back(fmt::format("time.end={:g}", forced_end));
      requests.push_back(study_run(runs, fmt::format("forced_T{:g}_{}", o.forced_T, dp_tag(dp)),
                                   o.forced_scene, e));
    }
    const auto description = std::make_shared<std::string>();
    const auto made = batch_runner(o.executor, o.no_run, o.jobs, o.threads, "study", description)(
        requests, 0.0, false, wec::version_string(), std::cout);
    for (std::size_t k = 0; k < decay_dps.size(); ++k) {
      const double dp = dps[k];
      const RunRecord& rec = made[k].record;
      Level l = level_of(made[k], dp);
      calibration::DecayRecord d{"decay_" + dp_tag(dp), rec.time, rec.channel(o.body + ".theta")};
      calibration::FreeDecayOptions fo;
      fo.simulator = body.decay_simulator_for(0.0);  // with body.hydrostatic_moment: geometry only
      const std::vector<calibration::DecayRecord> one{d};
      // the damped period from the first extrema after release (robust to an SPH equilibrium
      // that differs from the ROM's, which a whole-trajectory fit about the ROM's θ_eq is not)
      const auto ex = analysis::decay_from_extrema(d.time, d.theta, o.decay_extrema);
      l.value = ex.period;
      l.residual = std::nan("");
      try {
        const auto fit = calibration::fit_free_decay(
            one, calibration::PitchDecayModel{body.inertia, body.hydrostatic_moment}, fo);
        l.residual = fit.residual.front();
        fmt::print(
            "  decay dp {:g} m: whole-trajectory fit natural period {:.4f} s, residual "
            "{:.3g}\n",
            dp, fit.natural_period, l.residual);
      } catch (const calibration::CalibrationError& err) {
        fmt::print("  decay dp {:g} m: no whole-trajectory fit ({})\n", dp, err.what());
      }
      decay.push_back(l);
      Level z = l;
      z.value = ex.zeta;
      z.residual = std::nan("");  // the fit's residual belongs to the period row
      decay_zeta.push_back(z);
      fmt::print("  decay dp {:g} m: damped period {:.4f} s, damping ratio {:.4f}\n", dp, l.value,
                 ex.zeta);
    }
    for (std::size_t k = 0; k < (o.no_wave ? 0 : dps.size()); ++k) {
      const double dp = dps[k];
      const RunRecord& rec = made[decay_dps.size() + k].record;
      Level l = level_of(made[decay_dps.size() + k], dp);
      const auto w = calibration::measure_wave_height(
          rec, o.gauge, o.T, std::max(rec.time.front(), rec.time.back() - o.periods * o.T),
          rec.time.back());
      l.value = w.height;
      l.residual = w.residual;
      wave.push_back(l);
      fmt::print("  wave dp {:g} m: height at {} {:.4f} m (target {:g} m)\n", dp, o.gauge, l.value,
                 o.H);
    }
    // forced pitch: the impedance the particle float shows at one period, and the linear
    // optimum damping it implies (the in-phase part taken against the ROM's hydrostatics, so
    // the apparent added inertia holds any added stiffness: |Z| needs no split of the two)
    const double omega_f = 2 * std::numbers::pi / o.forced_T;
    const rom::LinearCoefficients lin = rom::linearise(device, omega_f);
    const double device_dk = device.hydro.added_stiffness;
    const double ia_theory = lin.added_inertia - device_dk / (omega_f * omega_f);
    const double c_opt_theory = rom::linear_optimal_damping(lin);
    const std::size_t first_forced = decay_dps.size() + (o.no_wave ? 0 : dps.size());
    const calibration::ForcedOscillationModel forced_model{calibration::MeasuredMoment::fluid,
                                                           body.inertia, body.hydrostatic_moment};
    for (std::size_t k = 0; k < forced_dps.size(); ++k) {
      const double dp = forced_dps[k];
      const RunRecord& rec = made[first_forced + k].record;
      const std::vector<double> m = rec.sum({o.body + ".moment_fluid", o.body + ".moment_gravity"});
      const auto fit =
          calibration::fit_forced_oscillation({rec.time, rec.channel(o.body + ".theta"), m, omega_f,
                                               o.forced_settle_periods * o.forced_T},
                                              forced_model);
      rom::LinearCoefficients c = lin;
      c.added_inertia = fit.added_inertia;
      c.damping = fit.damping;
      c.stiffness -= device_dk;  // the apparent added inertia already holds it
      Level l = level_of(made[first_forced + k], dp);
      l.residual = fit.moment_residual;
      l.value = fit.added_inertia;
      forced_ia.push_back(l);
      l.value = fit.damping;
      forced_b.push_back(l);
      l.value = rom::linear_optimal_damping(c);
      forced_c_opt.push_back(l);
      fmt::print(
          "  forced T {:g} s dp {:g} m: θa {:.4f} rad, apparent I_a {:.5g} kg·m², B_eq {:.5g} "
          "N·m·s/rad, C_opt {:.5g} N·s/m (moment residual {:.3g}, drift {:.2g})\n",
          o.forced_T, dp, fit.amplitude, fit.added_inertia, fit.damping, l.value,
          fit.moment_residual, fit.drift);
    }
    // a whole calibration plan at each dp: what the tool answers at that resolution
    std::vector<double> plan_dps = o.plan_dps.empty() ? dps : o.plan_dps;
    std::sort(plan_dps.begin(), plan_dps.end(), std::greater<>());
    if (o.plan.empty()) plan_dps.clear();
    const double omega_p = 2 * std::numbers::pi / o.plan_T;
    for (double dp : plan_dps) {
      const std::string tag = dp_tag(dp);
      calibration::CalibrationPlan plan = calibration::read_calibration_plan(
          o.plan, {"calibration.runs=" + (fs::path(runs) / ("plan_" + tag)).string(),
                   "calibration.output=" + (fs::path(o.out) / ("device_" + tag + ".toml")).string(),
                   fmt::format("sph.dp={:g}", dp)});
      // every run at this dp: the plan's own dp edit replaced
      std::erase_if(plan.scene_edits,
                    [](const std::string& e) { return e.rfind("domain.dp=", 0) == 0; });
      plan.scene_edits.push_back(fmt::format("domain.dp={:g}", dp));
      const rom::Device start = rom::read_device_file(plan.device, plan.device_edits);
      const auto got = calibration::obtain_runs_by(
          plan, batch_runner(o.executor, o.no_run, o.jobs, o.threads, "study", description),
          wec::version_string(), std::cout);
      const auto res = calibration::calibrate(plan, got, calibration::body_model_of(start),
                                              wec::version_string());
      for (const auto& pr : res.problems)
        fmt::print("  plan dp {:g} m: POOR FIT (kept, in the device's provenance): {}\n", dp, pr);
      calibration::write_text_file(
          plan.output,
          calibration::calibrated_device_text(
              plan, res,
              fmt::format("wec study accuracy --plan {} (at --plan-dp {:g})", o.plan, dp),
              wec::version_string(), *description));
      const rom::Device dev = rom::read_device_file(plan.output);
      const rom::LinearCoefficients c = rom::linearise(dev, omega_p);
      const rom::Optimum best = regular_optimum(dev, o.plan_H, o.plan_T);
      Level l;
      l.dp = dp;
      l.residual = static_cast<double>(res.problems.size());
      for (const auto& r : got) {
        l.wall += r.record.wall_seconds;
        l.cpu_hours += r.record.wall_seconds * r.record.threads / 3600.0;
        l.particles = std::max(l.particles, r.record.initial_particles);
        l.reused = l.reused || r.reused;
      }
      l.rate = std::nan("");
      auto row = [&](std::vector<Level>& v, double value) {
        l.value = value;
        v.push_back(l);
      };
      row(plan_ia, c.added_inertia - dev.hydro.added_stiffness / (omega_p * omega_p));
      row(plan_b, c.damping);
      row(plan_x, c.excitation_amplitude);
      row(plan_c, best.C_opt);
      row(plan_p, best.P_opt);
      fmt::print(
          "  plan dp {:g} m: at T {:g} s apparent I_a {:.5g} kg·m², B {:.5g} N·m·s/rad, |X| "
          "{:.5g} N·m/m; ROM ({}) H {:g} m: C_opt {:.5g}, P_opt {:.5g} W ({} runs, {:.3g} CPU "
          "hours, wrote {})\n",
          dp, o.plan_T, plan_ia.back().value, c.damping, c.excitation_amplitude, dev.fidelity,
          o.plan_H, best.C_opt, best.P_opt, got.size(), l.cpu_hours, plan.output);
    }
    std::ofstream csv((fs::path(o.out) / "resolution.csv").string());
    csv << "quantity,dp,value,error_vs_finest,error_vs_theory,error_vs_extrapolated,wall_seconds,"
           "cpu_hours,particles,particle_steps_per_second,residual\n";
    // one quantity against dp: error against the finest run, theory and the Richardson limit
    // of the finest three (where an order is observed), with the cost of each run
    auto table = [&](const std::string& what, const std::vector<Level>& ls, double theory,
                     const std::string& unit, const std::string& theory_name, double reference,
                     const std::string& reference_name) {
      const double finest = ls.back().value;
      const std::size_t n = ls.size();
      const auto ext = calibration::limit_of(ls[n - 1].dp, ls[n - 2].dp, ls[n - 3].dp,
                                             ls[n - 1].value, ls[n - 2].value, ls[n - 3].value);
      md << "| dp (m) | particles | " << what << " (" << unit
         << ") | error vs finest | error vs dp → 0 | error vs " << theory_name
         << " | residual | wall time (s) | CPU hours | particle-steps/s |\n"
         << "|---|---|---|---|---|---|---|---|---|---|\n";
      for (const auto& l : ls) {
        const double ef = (l.value - finest) / finest, et = (l.value - theory) / theory;
        const double ee = ext.valid() ? (l.value - ext.value) / ext.value : std::nan("");
        md << fmt::format("| {:g} | {} | {:.4f} | {:+.2f}% | {} | {:+.2f}% | {} | {} | {} | {} |\n",
                          l.dp, l.particles, l.value, 100 * ef, fmt_or_dash(100 * ee, "{:+.2f}%"),
                          100 * et, fmt_or_dash(l.residual, "{:.3g}"),
                          fmt_or_dash(l.wall, "{:.0f}"), fmt_or_dash(l.cpu_hours, "{:.3g}"),
                          fmt_or_dash(l.rate, "{:.3g}"));
        csv << fmt::format("{},{},{:.8g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{},{:.6g},{:.6g}\n",
                           what, l.dp, l.value, ef, et, ee, l.wall, l.cpu_hours, l.particles,
                           l.rate, l.residual);
      }
      if (!ext.valid()) {
        if (std::isfinite(ext.order)) {
          const auto naive =
              calibration::richardson(ls[n - 1].dp, ls[n - 2].dp, ls[n - 3].dp, ls[n - 1].value,
                                      ls[n - 2].value, ls[n - 3].value);
          md << fmt::format(
              "\nObserved order of convergence (finest three): {:.2f}, below {:g}: they converge "
              "monotonically but not yet in their asymptotic range, so no limit dp → 0 is "
              "extrapolated (Richardson at this order would give {:.4g} {}). The finest run is "
              "the best estimate here; it moved {:+.1f}% from the one before it.\n\n",
              ext.order, calibration::kMinExtrapolationOrder, naive.value, unit,
              100 * (ls[n - 1].value - ls[n - 2].value) / ls[n - 2].value);
        } else {
          md << "\nObserved order of convergence (finest three): none (no limit)\n\n";
        }
        return;
      }
      if (std::isfinite(ext.order))
        md << fmt::format(
            "\nObserved order of convergence (finest three): {:.2f}. Richardson extrapolation to "
            "dp → 0: {:.4f} ± {:.4f} {} (the band is the fine-grid GCI, 1.25 × the distance from "
            "the finest run).",
            ext.order, ext.value, ext.uncertainty, unit);
      else
        md << fmt::format(
            "\nObserved order of convergence (finest three): none, the convergence oscillates. "
            "Limit dp → 0 taken as the middle of their range: {:.4f} ± {:.4f} {} (half the "
            "range).",
            ext.value, ext.uncertainty, unit);
      md << fmt::format(" {} {:.4g} {}: the limit is {:+.1f}% from it", theory_name, theory, unit,
                        100 * (ext.value - theory) / theory);
      if (std::isfinite(reference))
        md << fmt::format("; {} {:.4g} {}: {:+.1f}%", reference_name, reference, unit,
                          100 * (ext.value - reference) / reference);
      md << ".";
      bool cost_law_said = false;
      for (double tol : {0.10, 0.05, 0.02}) {
        const auto hit = std::find_if(ls.begin(), ls.end(), [&](const Level& l) {
          return std::abs(l.value - ext.value) <= tol * std::abs(ext.value);
        });
        if (hit != ls.end()) {
          md << fmt::format(" Within {:g}% of the limit: dp {:g} m, {} CPU hours.", 100 * tol,
                            hit->dp, fmt_or_dash(hit->cpu_hours, "{:.2g}"));
          continue;
        }
        md << fmt::format(" Within {:g}% of the limit: no run here", 100 * tol);
        const double dp_needed =
            calibration::spacing_for_tolerance(ls[n - 1].dp, ls[n - 1].value, ext, tol);
        if (std::isfinite(dp_needed)) {
          const auto cost = calibration::cost_at_spacing(
              ls[n - 1].dp, ls[n - 1].cpu_hours, ls[n - 2].dp, ls[n - 2].cpu_hours, dp_needed);
          std::string cost_text;
          if (std::isfinite(cost.value))
            cost_text = cost_law_said ? fmt::format(", about {:.2g} CPU hours per run", cost.value)
                                      : fmt::format(
                                            ", about {:.2g} CPU hours per run (the finest "
                                            "two runs' cost grows as dp^−{:.2g})",
                                            cost.value, cost.exponent);
          cost_law_said = cost_law_said || std::isfinite(cost.value);
          md << fmt::format("; at the observed order, dp ≈ {:.2g} m{}", dp_needed, cost_text);
        }
        md << ".";
      }
      md << "\n\n";
    };
    md << "## (a) SPH resolution\n\n";
    if (!o.no_decay) {
      md << "### Free-decay natural period\n\n"
         << fmt::format(
                "Scene `{}`, released as in the file; damped period = 2 × the mean spacing of the "
                "first {} (at most) extrema of θ after release. Theory: the linear natural period "
                "of "
                "the "
                "device file `{}`, 2π sqrt((I + I_a)/K) = {:.4f} s (undamped). The fit residual "
                "column is that of the whole-trajectory fit about the ROM's equilibrium (– when "
                "no fit could be made).\n\n",
                o.decay_scene, o.decay_extrema, o.device, T_theory);
      table("damped period", decay, T_theory, "s", "linear theory", o.reference_period,
            "reference");
      md << fmt::format(
          "Damping ratio from the same extrema: ζ = δ / sqrt(4π² + δ²), δ the mean of 2 ln of "
          "the ratio of successive swings (extremum to extremum). Theory: the device file's "
          "radiation damping at its natural period, B / (2 (I + I_a) ω_n) = {:.4f}.\n\n",
          zeta_theory);
      table("damping ratio", decay_zeta, zeta_theory, "–", "linear theory", std::nan(""), "");
    }
    if (!o.no_wave) {
      md << "### Wave height at the float position\n\n"
         << fmt::format(
                "Scene `{}` (no float), wave maker H = {:g} m, T = {:g} s, {:g} s; height = 2 × "
                "the first harmonic of `{}` over the last {} periods. Theory: the wave maker's "
                "target height.\n\n",
                o.wave_scene, o.H, o.T, o.wave_end, o.gauge, o.periods);
      table("wave height", wave, o.H, "m", "target", std::nan(""), "");
    }
    if (forced_dps.size() >= 3) {
      md << "### Forced pitch in still water\n\n"
         << fmt::format(
                "Scene `{}`, θ = θa sin ωt about the hinge with θa = {:g} rad, T = {:g} s "
                "(ramp 1 T), {:g} s; Fourier projection of the fluid + gravity moment over the "
                "last {} periods after {} settling ones, against the ROM's hydrostatics "
                "(calibration/forced_oscillation, as `wec calibrate` fits a forced run). The "
                "apparent added inertia −Re(R1/Θ)/ω² holds any added stiffness (ΔK/ω²); the "
                "residual column is the moment's share outside its first harmonic. Theory: the "
                "device file `{}` at ω = {:.4f} rad/s.\n\n",
                o.forced_scene, o.forced_amplitude, o.forced_T, forced_end, o.forced_periods,
                o.forced_settle_periods, o.device, omega_f);
      table("apparent added inertia", forced_ia, ia_theory, "kg·m²", "linear theory", std::nan(""),
            "");
      md << "Equivalent linear damping B_eq at this amplitude (radiation + viscous + numerical; "
            "theory: radiation alone).\n\n";
      table("damping B_eq", forced_b, lin.damping, "N·m·s/rad", "linear theory", std::nan(""), "");
      md << fmt::format(
          "The optimum linear PTO damping in regular waves of this period, C_opt = sqrt(B_eq² "
          "+ (K/ω − ω(I + I_a))²) / r² (rom/linear_theory, K the ROM's hydrostatic stiffness "
          "at θ_eq = {:.4f} rad, r = {:.4f} m/rad the lever): the damping the ROM calibrated "
          "from this run would choose at its linear level. It needs no wave run: excitation "
          "scales the power, not the optimum.\n\n",
          lin.theta_eq, lin.lever);
      table("C_opt", forced_c_opt, c_opt_theory, "N·s/m", "linear theory", o.reference_c_opt,
            "reference");
    }
    if (plan_ia.size() >= 3) {
      const double omega_p = 2 * std::numbers::pi / o.plan_T;
      const rom::LinearCoefficients lt = rom::linearise(device, omega_p);
      const rom::Optimum theory = regular_optimum(device, o.plan_H, o.plan_T);
      md << "### The calibration plan at each dp\n\n"
         << fmt::format(
                "Plan `{}` made at each dp (every run's `domain.dp` set to it; runs in "
                "RUNS/plan_dpX, the device file it writes in OUT/device_dpX.toml), then read as "
                "the ROM reads it at T = {:g} s (ω = {:.4f} rad/s; the table interpolated where T "
                "is not one of the plan's periods) and optimised by the ROM at its own fidelity "
                "in the regular wave H = {:g} m, T = {:g} s: what `wec optimise` answers with a "
                "device calibrated at that dp. Wall time and CPU hours: the plan's runs, summed; "
                "particles: its largest run; the residual column: the calibration's poor fits "
                "(kept in the device's provenance). Theory: the device file `{}`.\n\n",
                o.plan, o.plan_T, omega_p, o.plan_H, o.plan_T, o.device);
      table("plan: apparent added inertia", plan_ia,
            lt.added_inertia - device.hydro.added_stiffness / (omega_p * omega_p), "kg·m²",
            "linear theory", std::nan(""), "");
      table("plan: radiation damping B", plan_b, lt.damping, "N·m·s/rad", "linear theory",
            std::nan(""), "");
      table("plan: excitation |X|", plan_x, lt.excitation_amplitude, "N·m/m", "linear theory",
            std::nan(""), "");
      table("plan: ROM C_opt", plan_c, theory.C_opt, "N·s/m", "linear theory", o.reference_c_opt,
            "reference");
      table("plan: ROM P_opt", plan_p, theory.P_opt, "W", "linear theory", std::nan(""), "");
    }
  }

  // ---- (b) ROM fidelity against SPH spot-checks ----
  std::vector<FidelityRow> rows;
  for (const auto& s : o.spotchecks) {
    auto r = fidelity_study(s);
    rows.insert(rows.end(), r.begin(), r.end());
  }
  if (!rows.empty()) {
    std::ofstream csv((fs::path(o.out) / "fidelity.csv").string());
    csv << "spotcheck,level,H,T,factor,C,P_rom,P_sph,rel_error,seconds_per_evaluation,sph_dp\n";
    md << "## (b) ROM fidelity against SPH spot-checks\n\n"
       << "Mean power of each ROM level at the spot-check dampings, against SPH's; time per "
          "evaluation is the wall time of one mean-power evaluation (CVODE, 3 ramp + 5+ "
          "transient + 30 averaged periods). Where the spot-check measured the wave its SPH "
          "tank delivers at the float (`wec spotcheck --incident`), the ROM runs in that wave "
          "(its height in brackets).\n\n"
       << "| spot-check | level | C/C_opt | C (N·s/m) | P_rom (W) | P_sph (W) | error | time per "
          "evaluation (ms) |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : rows) {
      const double err = (r.P_rom - r.P_sph) / r.P_sph;
      const std::string wave =
          std::abs(r.H - r.H_asked) > 1e-9 * r.H_asked
              ? fmt::format("H {:g} ({:.4g} at the float) T {:g}", r.H_asked, r.H, r.T)
              : fmt::format("H {:g} T {:g}", r.H, r.T);
      md << fmt::format(
          "| {} (SPH dp {:g}) | {} | {:g} | {:.5g} | {:.4g} | {:.4g} | "
          "{:+.1f}% | {:.2f} |\n",
          wave, r.dp, r.level, r.factor, r.C, r.P_rom, r.P_sph, 100 * err,
          1e3 * r.seconds_per_eval);
      csv << fmt::format("{},{},{},{},{},{:.8g},{:.8g},{:.8g},{:.6g},{:.6g},{}\n", r.spotcheck,
                         r.level, r.H, r.T, r.factor, r.C, r.P_rom, r.P_sph, err,
                         r.seconds_per_eval, r.dp);
    }
    md << "\n";
  }
  const std::string md_file = (fs::path(o.out) / "ACCURACY.md").string();
  // the figure is named after the document (ACCURACY_3D.md -> accuracy_3d.png), so two studies
  // can share docs/
  std::string png_name = o.doc.empty() ? "ACCURACY" : fs::path(o.doc).stem().string();
  std::transform(png_name.begin(), png_name.end(), png_name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  png_name += ".png";
  const std::string png = (fs::path(o.out) / png_name).string();
  md << "![error against cost](" << png_name << ")\n\n`" << png_name
     << "`: `tools/plot_accuracy.py " << o.out
     << "` (SPH error against dp and against CPU hours per run, each quantity against its "
        "limit dp → 0 where one is extrapolated; ROM power error against time per evaluation "
        "per level).\n";
  {
    std::ofstream f(md_file);
    f << md.str();
  }
  fmt::print("  wrote {}\n", md_file);
  const fs::path exe(own_executable());
  std::string tool;
  for (const fs::path& p :
       {fs::path("tools/plot_accuracy.py"), exe.parent_path() / "../../tools/plot_accuracy.py"})
    if (fs::is_regular_file(p)) tool = fs::absolute(p).lexically_normal().string();
  if (tool.empty() ||
      std::system(fmt::format("/usr/bin/python3 '{}' '{}' --out '{}'", tool, o.out, png).c_str()))
    fmt::print("  plot FAILED or tools/plot_accuracy.py not found\n");
  if (!o.doc.empty()) {
    const fs::path doc(o.doc);
    fs::copy_file(md_file, doc, fs::copy_options::overwrite_existing);
    if (fs::exists(png))
      fs::copy_file(png, doc.parent_path() / png_name, fs::copy_options::overwrite_existing);
    fmt::print("  wrote {} and {}\n", o.doc, (doc.parent_path() / png_name).string());
  }
  return 0;
}

// An option of one positive number, its default shown.
void add_positive(CLI::App* c, const std::string& name, double& value, const std::string& help) {
  c->add_option(name, value, help)->check(CLI::PositiveNumber)->capture_default_str();
}

// An option counting wave or forcing periods (1 to 100), its default shown.
void add_period_count(CLI::App* c, const std::string& name, int& value, const std::string& help) {
  c->add_option(name, value, help)->check(CLI::Range(1, 100))->capture_default_str();
}

}  // namespace

void register_study_commands(CLI::App& app) {
  CLI::App* study = app.add_subcommand("study", "Studies: accuracy (what accuracy costs)");
  study->require_subcommand(1);
  auto o = std::make_shared<StudyOptions>();
  CLI::App* c = study->add_subcommand(
      "accuracy", "SPH resolution study and ROM fidelity levels against SPH spot-checks");
  c->add_option("--device", o->device, "device file (theory, ROM)")->capture_default_str();
  c->add_option("--decay-scene", o->decay_scene, "free-decay scene")->capture_default_str();
  c->add_option("--wave-scene", o->wave_scene, "empty wave tank scene")->capture_default_str();
  add_number_list(c, "--dp", o->dps, "particle spacings (three or more, comma-separated)");
  c->add_option("--decay-set", o->decay_sets, "scene edit for the decay runs (KEY=VALUE)");
  c->add_option("--wave-set", o->wave_sets, "scene edit for the wave runs (KEY=VALUE)");
  c->add_option("--decay-end", o->decay_end, "decay run length, s")->capture_default_str();
  c->add_option("--wave-end", o->wave_end, "wave run length, s")->capture_default_str();
  c->add_option("--H", o->H, "wave height, m")->capture_default_str();
  c->add_option("--T", o->T, "wave period, s")->capture_default_str();
  c->add_option("--gauge", o->gauge, "wave gauge at the float position")->capture_default_str();
  c->add_option("--decay-extrema", o->decay_extrema, "extrema of θ used for the damped period")
      ->capture_default_str();
  c->add_option("--periods", o->periods, "periods analysed at the end of each wave run")
      ->capture_default_str();
  c->add_option("--spotcheck", o->spotchecks,
                "a `wec spotcheck` result (DIR/spotcheck.toml) for the ROM fidelity study");
  c->add_option("--out", o->out, "result folder")->capture_default_str();
  c->add_option("--runs", o->runs, "SPH run folders (default OUT/runs); matching runs reused");
  c->add_option("--doc", o->doc, "also write the markdown here (e.g. docs/ACCURACY.md)");
  c->add_option("--threads", o->threads, "threads per SPH run")->capture_default_str();
  c->add_flag("--no-run", o->no_run, "use only existing runs");
  c->add_option("--jobs", o->jobs, "SPH runs made side by side, each its own process")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  c->add_flag("--skip-sph", o->skip_sph, "only the ROM fidelity part (b)");
  c->add_option("--reference-period", o->reference_period,
                "a measured or published damped period to set the limit beside, s (e.g. 1.9, "
                "the seed's)");
  c->add_flag("--no-wave", o->no_wave, "resolution study of the free decay only (no wave runs)");
  c->add_flag("--no-decay", o->no_decay, "no free-decay runs (with --forced-scene or --plan)");
  c->add_option("--forced-scene", o->forced_scene,
                "forced-pitch scene (prescribed rotation about the hinge): adds the forced study");
  c->add_option("--forced-set", o->forced_sets, "scene edit for the forced runs (KEY=VALUE)");
  add_number_list(c, "--forced-dp", o->forced_dps,
                  "spacings of the forced runs (default: --dp; comma-separated)");
  add_positive(c, "--forced-T", o->forced_T, "forcing period, s");
  add_positive(c, "--forced-amplitude", o->forced_amplitude, "pitch amplitude, rad");
  add_period_count(c, "--forced-settle-periods", o->forced_settle_periods,
                   "periods left out before the projection (the ramp is one)");
  add_period_count(c, "--forced-periods", o->forced_periods, "periods projected");
  c->add_option("--plan", o->plan,
                "a calibration plan to make at each --plan-dp: the ROM's answer against dp");
  add_number_list(c, "--plan-dp", o->plan_dps,
                  "spacings of the plan (default: --dp; comma-separated)");
  add_positive(c, "--plan-H", o->plan_H, "regular wave height of the plan's optimum, m");
  add_positive(c, "--plan-T", o->plan_T, "regular wave period of the plan's optimum, s");
  c->add_option("--reference-c-opt", o->reference_c_opt,
                "a published optimum damping at the forcing period to set the limit beside, N·s/m "
                "(e.g. 2e4, the seed's)");
  add_executor_options(c, o->executor);
  c->callback([o] {
    check_executor(o->executor, "study accuracy");
    try {
      study_accuracy(*o);
    } catch (const calibration::RunsQueued& e) {
      end_with_runs_queued("study accuracy", e);
    } catch (const RunsStopped& e) {  // the runs checkpointed; exit as `wec run` does
      std::cerr << "wec study accuracy: " << e.what() << "\n";
      throw CLI::RuntimeError(128 + e.signal);
    } catch (const input::InputError& e) {
      std::cerr << "wec study accuracy: " << e.what() << "\n";
      throw CLI::RuntimeError(2);
    } catch (const std::exception& e) {
      std::cerr << "wec study accuracy: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace wec::cli
