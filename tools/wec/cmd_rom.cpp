// wec optimise / sweep / power-matrix: the reduced-order pitch model (rom/) from the command line.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "rom/device_file.hpp"
#include "rom/linear_theory.hpp"
#include "rom/optimise.hpp"
#include "rom/power.hpp"
#include "sph/input/parameter_dictionary.hpp"
#include "tools/wec/commands.hpp"
#include "tools/wec/json.hpp"

namespace wec::cli {

namespace {

using rom::Device;
using rom::Fidelity;

// Options every ROM command shares.
struct RomOptions {
  std::string device_file;
  std::vector<std::string> sets;
  std::string fidelity;  // empty: the device file's [model] fidelity
  std::string out;
  double rtol = 1e-6, atol = 1e-8;
  double ramp_periods = 3, transient_periods = 5, periods = 30;
  bool allow_breaking = false;
  bool quiet = false;
};

struct WaveOptions {
  std::string kind = "regular";
  double H = 0.25, T = 2.8;
};

struct DampingOptions {
  double C_min = 0, C_max = 0, decades = 2;
  int scan_points = 13;
  std::string global = "scan", local = "bobyqa";
};

void add_rom_options(CLI::App* c, RomOptions& o) {
  c->add_option("device", o.device_file, "device file (TOML, see docs/DEVICE.md)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--set", o.sets, "override a device-file key: KEY=VALUE (repeatable)");
  c->add_option("--fidelity", o.fidelity,
                "model level: linear | nonlinear-hydrostatics | +radiation-memory | "
                "+nonlinear-froude-krylov (joined with '+'; default: the device file's)");
  c->add_option("--out", o.out, "directory for JSON + CSV results");
  c->add_option("--rtol", o.rtol, "CVODE relative tolerance")->capture_default_str();
  c->add_option("--atol", o.atol, "CVODE absolute tolerance (rad, rad/s)")->capture_default_str();
  c->add_option("--ramp-periods", o.ramp_periods, "excitation ramp, wave periods")
      ->capture_default_str();
  c->add_option("--transient-periods", o.transient_periods,
                "periods discarded after the ramp (regular waves)")
      ->capture_default_str();
  c->add_option("--periods", o.periods, "periods averaged (regular waves)")->capture_default_str();
  c->add_flag("--allow-breaking", o.allow_breaking, "run waves past Miche's breaking limit");
  c->add_flag("--quiet,-q", o.quiet, "print only the result line");
}

void add_wave_options(CLI::App* c, WaveOptions& w) {
  c->add_option("--wave", w.kind, "wave kind")
      ->check(CLI::IsMember({"regular"}))
      ->capture_default_str();
  c->add_option("--H", w.H, "regular wave height, m")->capture_default_str();
  c->add_option("--T", w.T, "regular wave period, s")->capture_default_str();
}

void add_damping_options(CLI::App* c, DampingOptions& d) {
  c->add_option("--C-min", d.C_min,
                "lower bound on C (PTO units); default: linear optimum / 10^decades");
  c->add_option("--C-max", d.C_max, "upper bound on C; default: linear optimum * 10^decades");
  c->add_option("--decades", d.decades, "half-width of the default bracket, decades")
      ->capture_default_str();
  c->add_option("--scan-points", d.scan_points, "points of the coarse global bracket")
      ->capture_default_str();
  c->add_option("--global", d.global, "coarse global method")
      ->check(CLI::IsMember({"scan", "direct-l"}))
      ->capture_default_str();
  c->add_option("--local", d.local, "local method")
      ->check(CLI::IsMember({"bobyqa", "cobyla"}))
      ->capture_default_str();
}

Device load_device(const RomOptions& o) {
  return rom::read_device_file(o.device_file, o.sets);
}

Fidelity pick_fidelity(const RomOptions& o, const Device& d) {
  try {
    return Fidelity::parse(o.fidelity.empty() ? d.fidelity : o.fidelity);
  } catch (const std::invalid_argument& e) {
    throw input::InputError(std::string("--fidelity: ") + e.what());
  }
}

rom::RegularOptions regular_options(const RomOptions& o) {
  rom::RegularOptions r;
  r.ramp_periods = o.ramp_periods;
  r.transient_periods = o.transient_periods;
  r.periods = o.periods;
  r.tol.rtol = o.rtol;
  r.tol.atol = o.atol;
  r.allow_breaking = o.allow_breaking;
  if (!(o.periods >= 1) || !(o.ramp_periods >= 0) || !(o.transient_periods >= 0))
    throw input::InputError("--periods must be >= 1, --ramp-periods and --transient-periods >= 0");
  if (!(o.rtol > 0) || !(o.atol > 0)) throw input::InputError("--rtol and --atol must be positive");
  return r;
}

rom::OptimiseOptions optimise_options(const DampingOptions& d, double centre) {
  rom::OptimiseOptions o;
  o.C_min = d.C_min;
  o.C_max = d.C_max;
  o.centre = centre;
  o.decades = d.decades;
  o.scan_points = d.scan_points;
  o.global = d.global;
  o.local = d.local;
  return o;
}

std::string pto_units(const Device& d) {
  return d.pto.kind == rom::PtoKind::Rotary ? "N·m·s/rad" : "N·s/m";
}

void make_out_dir(const std::string& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw input::InputError(
        fmt::format("--out {}: cannot create directory: {}", dir, ec.message()));
}

// Runs a command body with the project's error convention (commands.hpp).
template <class F>
void guarded(F&& body) {
  try {
    body();
  } catch (const input::InputError& e) {
    std::fprintf(stderr, "wec: %s\n", e.what());
    throw CLI::RuntimeError(2);
  } catch (const CLI::Error&) {
    throw;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wec: %s\n", e.what());
    throw CLI::RuntimeError(1);
  }
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// ---- wec optimise ----

void run_optimise(const RomOptions& o, const WaveOptions& w, const DampingOptions& dopt) {
  const auto t0 = std::chrono::steady_clock::now();
  const Device device = load_device(o);
  const Fidelity fid = pick_fidelity(o, device);
  const rom::RegularPowerProblem problem(device, fid, w.H, w.T, regular_options(o));
  const auto& lin = problem.linear();
  const double C_lin = rom::linear_optimal_damping(lin);
  const rom::Optimum opt = rom::optimise_damping([&](double C) { return problem.power(C); },
                                                 optimise_options(dopt, C_lin));
  const rom::CaptureWidth cw = problem.capture_width(opt.P_opt);
  const double r2 = lin.lever * lin.lever;
  const double wall = seconds_since(t0);
  const std::string u = pto_units(device);
  const rom::LinearResponse lr = rom::linear_response(lin, 0.5 * w.H, C_lin);

  if (o.quiet) {
    fmt::print("C_opt {:.6g} {} P_opt {:.6g} W CWR {:.4f}\n", opt.C_opt, u, opt.P_opt, cw.cwr_deep);
  } else {
    fmt::print("wec optimise: {} ({}), regular wave H = {:g} m, T = {:g} s, depth {:g} m\n",
               device.source, fid.name(), w.H, w.T, device.water.depth);
    fmt::print(
        "  C_opt       {:.5g} {}   ({:.5g} N·m·s/rad about the hinge; lever r = {:.4g} m/rad)\n",
        opt.C_opt, u, opt.C_opt * r2, lin.lever);
    fmt::print("  P_opt       {:.5g} W\n", opt.P_opt);
    fmt::print(
        "  CWR         {:.4f} (deep-water P_w = {:.5g} W/m, seed Eq. 9), {:.4f} (finite-depth P_w "
        "= {:.5g} W/m)\n",
        cw.cwr_deep, cw.incident_deep, cw.cwr_finite, cw.incident_finite);
    fmt::print("  bracket     [{:.4g}, {:.4g}] {} ({} points), peak refined in [{:.4g}, {:.4g}]\n",
               opt.C_min, opt.C_max, u, opt.global_evaluations, opt.local_lo, opt.local_hi);
    fmt::print(
        "  evaluations {} ({} global + {} local, {}), {}{}\n", opt.evaluations,
        opt.global_evaluations, opt.local_evaluations, opt.method,
        opt.multimodal ? fmt::format("MULTI-MODAL: {} peaks", opt.peaks) : std::string("uni-modal"),
        opt.at_bound ? ", optimum AT THE BRACKET EDGE (widen --C-min/--C-max)" : "");
    fmt::print(
        "  linear theory C_opt {:.5g} {}, P {:.5g} W (closed form at theta_eq = {:.4g} rad)\n",
        C_lin, u, lr.power, lin.theta_eq);
    fmt::print("  wall time   {:.3f} s\n", wall);
  }
  if (o.out.empty()) return;
  make_out_dir(o.out);
  Json j = Json::object();
  j.set("device", device.source)
      .set("fidelity", fid.name())
      .set("wave", Json::object()
                       .set("kind", "regular")
                       .set("H", w.H)
                       .set("T", w.T)
                       .set("depth", device.water.depth))
      .set("pto_kind", device.pto.kind == rom::PtoKind::Rotary ? "rotary" : "linear")
      .set("pto_units", u)
      .set("C_opt", opt.C_opt)
      .set("C_opt_rotational", opt.C_opt * r2)
      .set("pto_lever", lin.lever)
      .set("P_opt", opt.P_opt)
      .set("cwr_deep", cw.cwr_deep)
      .set("cwr_finite_depth", cw.cwr_finite)
      .set("incident_power_deep", cw.incident_deep)
      .set("incident_power_finite_depth", cw.incident_finite)
      .set("bracket", std::vector<double>{opt.C_min, opt.C_max})
      .set("refined_in", std::vector<double>{opt.local_lo, opt.local_hi})
      .set("evaluations", opt.evaluations)
      .set("global_evaluations", opt.global_evaluations)
      .set("local_evaluations", opt.local_evaluations)
      .set("method", opt.method)
      .set("peaks", opt.peaks)
      .set("multimodal", opt.multimodal)
      .set("at_bound", opt.at_bound)
      .set("peak_C", opt.peak_C)
      .set("linear_C_opt", C_lin)
      .set("linear_P_opt", lr.power)
      .set("theta_eq", lin.theta_eq)
      .set("wall_seconds", wall);
  j.write(o.out + "/optimum.json");
  std::ofstream csv(o.out + "/power_curve.csv");
  csv << "# wec optimise " << device.source << " --wave regular --H " << w.H << " --T " << w.T
      << " (" << fid.name() << "): every evaluation, sorted by C\n";
  csv << "C,C_rotational,P,cwr_deep,cwr_finite_depth\n";
  for (const auto& p : opt.evaluated) {
    const auto c = problem.capture_width(p.P);
    csv << fmt::format("{:.10g},{:.10g},{:.10g},{:.8g},{:.8g}\n", p.C, p.C * r2, p.P, c.cwr_deep,
                       c.cwr_finite);
  }
  if (!o.quiet) fmt::print("  wrote {}/optimum.json, {}/power_curve.csv\n", o.out, o.out);
}

}  // namespace

void register_rom_commands(CLI::App& app) {
  {
    auto o = std::make_shared<RomOptions>();
    auto w = std::make_shared<WaveOptions>();
    auto d = std::make_shared<DampingOptions>();
    CLI::App* c = app.add_subcommand(
        "optimise", "optimal PTO damping C of a device in a wave (ROM: CVODE + NLopt)");
    add_rom_options(c, *o);
    add_wave_options(c, *w);
    add_damping_options(c, *d);
    c->callback([o, w, d] { guarded([&] { run_optimise(*o, *w, *d); }); });
  }
}

}  // namespace wec::cli
