// `wec spotcheck DEVICE.toml --wave regular --H .. --T .. --scene SCENE`: the ROM's optimal PTO
// damping checked with SPH. The ROM optimises C; SPH runs the scene (a hinged float with a linear
// PTO in a wave tank) at C_opt × each factor (default 1/2, 1, 2); both mean powers, their relative
// differences and whether SPH also ranks C_opt best go to OUT/spotcheck.json, and a plot of both
// P(C) curves to OUT/spotcheck.png (tools/plot_spotcheck.py). The device file's end stops go to
// the scene's PTO, so both solvers model one PTO.
//
// A wave maker seldom delivers exactly the wave asked for (at dp = 0.2 m in 3D the relaxation
// zone's H = 0.25 m, T = 2.3 s wave arrives at the float 4% high, 8% in power). With --incident
// (an empty-tank run of the same tank and wave) the ROM is driven by the height measured there at
// the float position, as the calibration referred the excitation to it, and the differences are
// taken against that. Without --incident, when the scene has a wave gauge at the float (or
// --gauge names one), the command makes that empty-tank run itself, one more job beside the
// float runs: the scene with the same edits, without the float and its probes.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "calibration/calibration_error.hpp"
#include "calibration/run_store.hpp"
#include "calibration/scene_edit.hpp"
#include "calibration/sph_power.hpp"
#include "calibration/wave_height.hpp"
#include "common/input/parameter_dictionary.hpp"
#include "common/waves/wave_theory.hpp"
#include "rom/device_file.hpp"
#include "rom/linear_theory.hpp"
#include "rom/optimise.hpp"
#include "rom/power.hpp"
#include "rom/pto.hpp"
#include "sph/scene/float_device.hpp"
#include "sph/version.hpp"
#include "sph/waves/piston_wavemaker.hpp"
#include "sph/waves/relaxation_zone_effect.hpp"
#include "tools/wec/child_stop.hpp"
#include "tools/wec/commands.hpp"
#include "tools/wec/executor.hpp"
#include "tools/wec/json.hpp"
#include "tools/wec/list_option.hpp"
#include "tools/wec/wave_maker.hpp"

namespace wec::cli {

namespace {

namespace fs = std::filesystem;

struct SpotcheckOptions {
  std::string device_file, scene, out = "out/spotcheck", runs, incident, gauge;
  std::string wave = "regular", fidelity, float_body = "float", paddle = "paddle";
  double H = 0.25, T = 2.8, end_time = 0;
  std::vector<std::string> device_sets, scene_sets;
  std::vector<double> factors{0.5, 1.0, 2.0};
  int periods = 3, threads = 1, jobs = 1;
  bool no_run = false, no_plot = false, no_incident = false;
  ExecutorOptions executor;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The element of an array of tables named `name`, or nullptr.
const toml::table* named(const toml::table& root, const std::string& array,
                         const std::string& name) {
  if (const auto* a = root[array].as_array())
    for (const auto& n : *a)
      if (const auto* t = n.as_table())
        if ((*t)["name"].value_or(std::string()) == name) return t;
  return nullptr;
}

// The float's vertical axis: the horizontal coordinates of its device's sphere centre (x in 2D;
// x, y in 3D), where a gauge in the empty tank measures the wave the float meets. `text` is a
// derived scene's (calibration::edited_scene_text: the float's device written in); the geometry
// is read by the scene reader's own sph::device_of, so the spot-check and the SPH float are one
// device. Empty when the scene has no float body of that name.
std::vector<double> float_axis(const std::string& text, const std::string& float_body) {
  auto dictionary = input::Dictionary::from_string(text, "the spot-check's scene");
  const input::Section root = dictionary->root();
  const int dim = static_cast<int>(root.section("domain").integer("dim"));
  for (const input::Section& body : root.sections("bodies")) {
    if (body.string("name", "") != float_body) continue;
    const auto device = sph::device_of(body, dim);
    if (!device) return {};
    std::vector<double> axis{device->sphere_centre.x()};
    if (dim == 3) axis.push_back(device->sphere_centre.y());
    return axis;
  }
  return {};
}

bool is_gauge(const toml::table& probe) {
  return probe["kind"].value_or(std::string()) == "surface_elevation";
}

// The scene's wave gauge at the float: the surface-elevation probe nearest the float's axis
// (float_axis), within half a particle spacing of it; empty when there is none.
std::string float_gauge(const toml::table& scene, const std::vector<double>& axis, double dp) {
  std::string best;
  double best_distance = 0.5 * dp;
  if (const auto* probes = scene["probes"].as_array(); probes && !axis.empty())
    for (const auto& n : *probes) {
      const auto* probe = n.as_table();
      const auto* at = probe ? (*probe)["position"].as_array() : nullptr;
      if (!at || !is_gauge(*probe) || at->size() != axis.size()) continue;
      double d2 = 0;
      for (std::size_t i = 0; i < axis.size(); ++i)
        d2 += std::pow((*at)[i].value_or(std::nan("")) - axis[i], 2);
      if (std::sqrt(d2) <= best_distance) {
        best_distance = std::sqrt(d2);
        best = (*probe)["name"].value_or(std::string());
      }
    }
  return best;
}

// The empty tank of a spot-check: the scene with the edits of every run but the float's (its PTO
// damping and end stops), without the float and the probes of it. The text starts with the
// derived scene's comments (source and edits) and says what was taken out.
std::string empty_tank_text(const std::string& scene_file, const std::vector<std::string>& edits,
                            const std::string& float_body) {
  const std::string derived = calibration::edited_scene_text(scene_file, edits);
  toml::table scene = toml::parse(derived);
  if (auto* bodies = scene["bodies"].as_array()) {
    for (std::size_t i = bodies->size(); i-- > 0;)
      if (const auto* b = bodies->get(i)->as_table();
          b && (*b)["name"].value_or(std::string()) == float_body)
        bodies->erase(bodies->cbegin() + static_cast<std::ptrdiff_t>(i));
    if (bodies->empty()) scene.erase("bodies");
  }
  if (auto* probes = scene["probes"].as_array())
    for (std::size_t i = probes->size(); i-- > 0;)
      if (const auto* p = probes->get(i)->as_table();
          p && (*p)["body"].value_or(std::string()) == float_body)
        probes->erase(probes->cbegin() + static_cast<std::ptrdiff_t>(i));
  std::size_t header = 0;  // the leading comment lines
  while (header < derived.size() && derived[header] == '#') {
    const auto eol = derived.find('\n', header);
    header = eol == std::string::npos ? derived.size() : eol + 1;
  }
  std::ostringstream out;
  out << derived.substr(0, header)
      << fmt::format("# and without the body '{}' and its probes: wec spotcheck's empty tank\n",
                     float_body)
      << toml::toml_formatter(scene) << "\n";
  return out.str();
}

// When the incident wave has reached the float: wave-maker ramp + travel at the group velocity
// (the float's start-up transient then needs about 2 T more). 0 when the scene does not say
// where the wave maker and the float are (`axis`: float_axis).
double wave_arrival(const toml::table& scene, const std::vector<double>& axis,
                    const SpotcheckOptions& o, double depth, double g) {
  const auto* body = named(scene, "bodies", o.float_body);
  const auto* zone = relaxation_zone(scene);
  const auto* paddle = named(scene, "bodies", o.paddle);
  if (!body || (!zone && !paddle)) return 0.0;
  const double x_maker = zone ? (*zone)["end"].value_or(0.0) : (*paddle)["upper"][0].value_or(0.0);
  const double x_float = axis.empty() ? x_maker : axis[0];
  // the same defaults as the scene reader's
  const double ramp =
      (zone ? (*zone)["ramp_periods"].value_or(sph::relaxation_zone_default_ramp_periods)
            : (*paddle)["prescribed"]["ramp_periods"].value_or(
                  waves::PistonWavemakerSpec{}.ramp_periods)) *
      o.T;
  const double omega = 2 * std::numbers::pi / o.T;
  const double k = waves::wavenumber(omega, depth, g);
  const double kh = k * depth;
  const double cg = 0.5 * omega / k * (1 + 2 * kh / std::sinh(2 * kh));
  return ramp + std::max(0.0, x_float - x_maker) / cg;
}

// The --incident run, checked against the spot-check before any SPH is run: the same wave, the
// same particle spacing, and no float in it.
calibration::RunRecord incident_run(const SpotcheckOptions& o, double dp) {
  if (o.gauge.empty())
    throw input::InputError(
        "--incident needs --gauge: the incident run's wave gauge at the float position");
  calibration::RunRecord rec = calibration::read_run_record(o.incident);
  toml::table scene;
  try {
    scene = calibration::scene_of_run(rec.scene);
  } catch (const input::InputError& e) {
    throw input::InputError(fmt::format("--incident {}: {}", rec.file, e.what()));
  }
  const auto [H, T] = wave_maker_wave(scene, o.paddle);
  auto differs = [](double a, double b) { return std::abs(a - b) > 1e-9 * std::abs(b); };
  if (differs(H, o.H) || differs(T, o.T))
    throw input::InputError(fmt::format(
        "--incident {}: its wave maker makes H = {:g} m, T = {:g} s; this spot-check's wave is "
        "H = {:g} m, T = {:g} s",
        rec.file, H, T, o.H, o.T));
  if (named(scene, "bodies", o.float_body))
    throw input::InputError(fmt::format(
        "--incident {}: it has the body '{}'; the incident wave comes from the tank without the "
        "float",
        rec.file, o.float_body));
  if (differs(rec.dp, dp))
    throw input::InputError(fmt::format(
        "--incident {}: its particle spacing is dp = {:g} m, the spot-check's runs use {:g} m",
        rec.file, rec.dp, dp));
  try {
    (void)rec.channel(o.gauge);
  } catch (const calibration::CalibrationError& e) {  // names the channels it has
    throw input::InputError(fmt::format("--gauge {}: {}", o.gauge, e.what()));
  }
  return rec;
}

// The device's end stops as the ROM models them (its stiffness: the file's, or the automatic
// 100 × the hydrostatic one), as edits of the scene's PTO: the SPH hinge then has the same stops
// (one law, common/pto/end_stop.hpp; angles on the same θ, the pose both files draw at θ = 0).
// Empty when the device has none.
std::vector<std::string> end_stop_edits(const rom::Pto& pto, const std::string& body) {
  if (!pto.has_end_stops()) return {};
  const auto& [lo, hi] = *pto.spec().end_stops;
  return {fmt::format("bodies.{}.pto.end_stops=[{}, {}]", body, lo, hi),
          fmt::format("bodies.{}.pto.end_stop_stiffness={}", body, pto.end_stop_stiffness()),
          fmt::format("bodies.{}.pto.end_stop_damping={}", body, pto.end_stop_damping())};
}

std::string find_plot_tool() {
  const fs::path exe(own_executable());
  for (const fs::path& p :
       {fs::path("tools/plot_spotcheck.py"), exe.parent_path() / "../../tools/plot_spotcheck.py",
        exe.parent_path() / "../tools/plot_spotcheck.py"})
    if (fs::is_regular_file(p)) return fs::absolute(p).lexically_normal().string();
  return {};
}

int spotcheck(const SpotcheckOptions& o) {
  const auto t_start = std::chrono::steady_clock::now();
  if (o.wave != "regular")
    throw input::InputError("--wave: the SPH spot-check makes regular waves only (--wave regular)");
  if (o.factors.empty() ||
      std::any_of(o.factors.begin(), o.factors.end(), [](double f) { return !(f > 0); }))
    throw input::InputError("--factors: give positive multiples of C_opt, e.g. 0.5,1,2");
  if (std::find(o.factors.begin(), o.factors.end(), 1.0) == o.factors.end())
    throw input::InputError("--factors must include 1 (the ROM optimum itself)");
  if (o.periods < 1) throw input::InputError("--periods must be >= 1");
  const rom::Device device = rom::read_device_file(o.device_file, o.device_sets);
  if (device.pto.kind != rom::PtoKind::Linear)
    throw input::InputError(o.device_file +
                            ": the SPH scenes model a linear PTO (cylinder damper); the device "
                            "file's [pto] kind must be \"linear\"");
  rom::Fidelity fid;
  try {
    fid = rom::Fidelity::parse(o.fidelity.empty() ? device.fidelity : o.fidelity);
  } catch (const std::invalid_argument& e) {
    throw input::InputError(std::string("--fidelity: ") + e.what());
  }

  // ---- the ROM: optimum and the P(C) curve around it ----
  const auto t_rom = std::chrono::steady_clock::now();
  const rom::RegularPowerProblem problem(device, fid, o.H, o.T);
  const double C_lin = rom::linear_optimal_damping(problem.linear());
  rom::OptimiseOptions oo;
  oo.centre = C_lin;
  const rom::Optimum opt = rom::optimise_damping([&](double C) { return problem.power(C); }, oo);
  const double rom_seconds = seconds_since(t_rom);
  std::vector<double> curve_C, curve_P;
  const double f_lo = std::min(0.25, *std::min_element(o.factors.begin(), o.factors.end()));
  const double f_hi = std::max(4.0, *std::max_element(o.factors.begin(), o.factors.end()));
  for (int i = 0; i <= 40; ++i) {
    const double C = opt.C_opt * f_lo * std::pow(f_hi / f_lo, i / 40.0);
    curve_C.push_back(C);
    curve_P.push_back(problem.power(C));
  }
  fmt::print("wec spotcheck: {} ({}), regular wave H = {:g} m, T = {:g} s\n", device.source,
             fid.name(), o.H, o.T);
  fmt::print("  ROM C_opt {:.5g} N·s/m, P_opt {:.5g} W ({} evaluations, {:.3f} s)\n", opt.C_opt,
             opt.P_opt, opt.evaluations, rom_seconds);

  // ---- SPH at each factor ----
  const std::string runs = o.runs.empty() ? (fs::path(o.out) / "runs").string() : o.runs;
  const std::string version = wec::version_string();
  const auto executor = std::make_shared<std::string>();
  const calibration::BatchRunner batch =
      batch_runner(o.executor, o.no_run, o.jobs, o.threads, "spotcheck", executor);
  struct Point {
    double factor, C;
    double P_rom;         // ROM at the wave compared: the incident run's height, else H
    double P_rom_target;  // ROM at the asked H
    double P_sph, t0, t1, wall;
    int periods;
    bool reused;
    std::string dir, scene, source;
    double dp;
  };
  std::vector<Point> points;
  double steady = 0.0, arrival = 0.0, dp = 0.0;  // the same for every point
  const toml::table source_scene = toml::parse_file(o.scene);
  const std::vector<std::string> stops = end_stop_edits(problem.model().pto(), o.float_body);
  // the edits of every run (the empty tank's too): the wave and the end time
  std::vector<std::string> tank_edits = wave_maker_edits(source_scene, o.paddle, o.H, o.T);
  if (o.end_time > 0) tank_edits.push_back(fmt::format("time.end={:g}", o.end_time));
  toml::table scene;         // the float runs' scene but for the PTO damping
  std::vector<double> axis;  // of the float, the same in every run
  // the scenes first (a scene error stops the command before any SPH), then the runs
  for (double f : o.factors) {
    const double C = opt.C_opt * f;
    std::vector<std::string> edits = o.scene_sets;
    edits.push_back(fmt::format("bodies.{}.pto.C={:.6g}", o.float_body, C));
    edits.insert(edits.end(), stops.begin(), stops.end());
    edits.insert(edits.end(), tank_edits.begin(), tank_edits.end());
    const std::string tag = fmt::format("C{:.4g}", C);
    const std::string scene_file = (fs::path(runs) / "scenes" / (tag + ".toml")).string();
    const std::string text = calibration::edited_scene_text(o.scene, edits);
    calibration::write_if_changed(scene_file, text);
    scene = toml::parse(text);
    if (!named(scene, "bodies", o.float_body) ||
        !(*named(scene, "bodies", o.float_body))["pto"].as_table())
      throw input::InputError(fmt::format("{}: no body '{}' with a [bodies.pto] table (--float)",
                                          o.scene, o.float_body));
    if (stops.empty() && (*named(scene, "bodies", o.float_body))["pto"]["end_stops"])
      throw input::InputError(fmt::format(
          "{}: the body '{}' has end stops and the device file {} has none: the ROM and SPH "
          "would model different PTOs (give the device file the same [pto] end_stops, "
          "end_stop_stiffness and end_stop_damping, e.g. with --device-set)",
          o.scene, o.float_body, o.device_file));
    if (points.empty()) axis = float_axis(text, o.float_body);
    arrival = wave_arrival(scene, axis, o, device.water.depth, device.water.gravity);
    steady = arrival > 0 ? arrival + 2 * o.T : 0.0;
    dp = scene["domain"]["dp"].value_or(0.0);
    const double P = problem.power(C);
    points.push_back(Point{f, C, P, P, 0, 0, 0, 0, 0, false, (fs::path(runs) / tag).string(),
                           scene_file, "", 0});
  }
  // ---- the incident wave: --incident, or an empty-tank run made here, one more job, when the
  // scene has a gauge at the float or --gauge names one ----
  if (o.no_incident && !o.incident.empty())
    throw input::InputError("--no-incident and --incident: give one or the other");
  std::optional<calibration::RunRecord> incident;
  std::string gauge = o.gauge;
  std::optional<calibration::RunRequest> empty_tank;
  if (!o.incident.empty()) {
    incident = incident_run(o, dp);
  } else if (!o.no_incident) {
    if (gauge.empty()) {
      gauge = float_gauge(scene, axis, dp);
    } else if (const auto* probe = named(scene, "probes", gauge); !probe || !is_gauge(*probe)) {
      throw input::InputError(fmt::format(
          "--gauge {}: {} has no surface_elevation probe of that name (the empty tank's gauge "
          "at the float)",
          gauge, o.scene));
    }
    if (gauge.empty()) {
      fmt::print(
          "  no empty-tank run: the scene has no wave gauge at the float (--gauge names one); "
          "P_rom is the ROM in the asked H\n");
    } else {
      const std::string file = (fs::path(runs) / "scenes" / "empty_tank.toml").string();
      std::vector<std::string> edits = o.scene_sets;
      edits.insert(edits.end(), tank_edits.begin(), tank_edits.end());
      calibration::write_if_changed(file, empty_tank_text(o.scene, edits, o.float_body));
      empty_tank =
          calibration::RunRequest{"'empty_tank'", file, (fs::path(runs) / "empty_tank").string()};
      fmt::print("  incident wave: the empty tank (the scene without '{}'), gauge '{}'\n",
                 o.float_body, gauge);
    }
  }
  // up to --jobs runs side by side, each its own `wec run` process, or one Slurm job array
  std::vector<calibration::RunRequest> requests;
  for (const Point& p : points)
    requests.push_back({"'" + fs::path(p.dir).filename().string() + "'", p.scene, p.dir});
  if (empty_tank) requests.push_back(*empty_tank);
  const auto outcomes = batch(requests, 0.0, false, version, std::cout);
  if (empty_tank) incident = outcomes.back().record;
  std::vector<calibration::RunRecord> records;
  for (std::size_t k = 0; k < points.size(); ++k) {
    records.push_back(outcomes[k].record);
    points[k].reused = outcomes[k].reused;
    // the time-step loop's wall time over every sitting of the run (docs/OUTPUT.md)
    points[k].wall = outcomes[k].reused ? std::nan("") : outcomes[k].record.wall_seconds;
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    Point& p = points[k];
    const calibration::MeanPower mp =
        calibration::mean_pto_power(records[k], o.float_body, o.T, o.periods);
    p.P_sph = mp.power;
    p.t0 = mp.t0;
    p.t1 = mp.t1;
    p.periods = mp.periods;
    p.source = mp.source;
    p.dp = records[k].dp;
  }

  std::size_t best = 0, at_opt = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (points[i].P_sph > points[best].P_sph) best = i;
    if (points[i].factor == 1.0) at_opt = i;
  }

  // ---- the wave delivered at the float (--incident): over the averaging window of the SPH
  // runs when the incident run covers it, else over its last periods after the wave arrived ----
  double H_compared = o.H;
  calibration::MeasuredWave delivered;
  bool same_window = false;
  std::vector<double> curve_P_compared = curve_P;
  if (incident) {
    const auto& t = incident->time;
    const Point& p = points[at_opt];
    // "the same window" to a hundredth of a period: the runs' last output times differ by a step
    const double t1 = std::min(p.t1, t.back());
    same_window = t.front() <= p.t0 + 1e-9 && t.back() >= p.t1 - 0.01 * o.T;
    delivered = same_window
                    ? calibration::measure_wave_height(
                          *incident, gauge, o.T, std::max(t.front(), t1 - p.periods * o.T), t1)
                    : calibration::measure_wave_height(
                          *incident, gauge, o.T,
                          std::max({t.front(), arrival, t.back() - o.periods * o.T}), t.back());
    H_compared = delivered.height;
    const rom::RegularPowerProblem at_float(device, fid, H_compared, o.T);
    for (Point& q : points) q.P_rom = at_float.power(q.C);
    for (std::size_t i = 0; i < curve_C.size(); ++i)
      curve_P_compared[i] = at_float.power(curve_C[i]);
  }

  // ---- report ----
  if (incident)
    fmt::print(
        "  incident wave at the float: H {:.4g} m (asked {:g} m), '{}' of {} over [{:.2f}, "
        "{:.2f}] s ({} T, {}; first-harmonic residual {:.3g}); P_rom is the ROM in that wave\n",
        delivered.height, o.H, gauge, incident->file, delivered.window.begin, delivered.window.end,
        delivered.periods,
        same_window ? "the SPH averaging window" : "the incident run's last periods",
        delivered.residual);
  const bool ranks_best = best == at_opt;
  const bool short_window = points[at_opt].t0 < steady;
  fmt::print("  {:>8} {:>11} {:>11} {:>11} {:>9}{}  window\n", "C/C_opt", "C N·s/m", "P_rom W",
             "P_sph W", "rel diff",
             incident ? fmt::format(" {:>13}", fmt::format("P_rom(H {:g})", o.H)) : "");
  for (const auto& p : points)
    fmt::print("  {:>8.3g} {:>11.5g} {:>11.5g} {:>11.5g} {:>8.1f}%{}  [{:.2f}, {:.2f}] s, {} T{}\n",
               p.factor, p.C, p.P_rom, p.P_sph, 100 * (p.P_rom - p.P_sph) / p.P_sph,
               incident ? fmt::format(" {:>13.5g}", p.P_rom_target) : "", p.t0, p.t1, p.periods,
               p.reused ? ", reused" : "");
  fmt::print("  SPH ranks C_opt best: {}{}\n", ranks_best ? "yes" : "NO",
             ranks_best ? "" : fmt::format(" (best: {:.3g} × C_opt)", points[best].factor));
  if (short_window)
    fmt::print(
        "  WARNING: the averaging window starts at {:.2f} s, before the wave is steady at the "
        "float (about {:.2f} s: paddle ramp + travel + 2 T); lengthen time.end\n",
        points[at_opt].t0, steady);

  fs::create_directories(o.out);
  Json pts = Json::array();
  for (const auto& p : points) {
    Json j = Json::object();
    j.set("factor", p.factor)
        .set("C", p.C)
        .set("P_rom", p.P_rom)
        .set("P_rom_target_wave", p.P_rom_target)
        .set("P_sph", p.P_sph)
        .set("rel_diff", (p.P_rom - p.P_sph) / p.P_sph)
        .set("window", std::vector<double>{p.t0, p.t1})
        .set("periods", p.periods)
        .set("sph_series", p.source)
        .set("dp", p.dp)
        .set("run", p.dir)
        .set("scene", p.scene)
        .set("reused", p.reused)
        .set("sph_wall_seconds", p.wall);
    pts.push(j);
  }
  Json edits = Json::array();
  Json j = Json::object();
  std::string sets;
  for (const auto& s : o.scene_sets) sets += (sets.empty() ? "" : "; ") + s;
  j.set("device", device.source)
      .set("fidelity", fid.name())
      .set("wave", Json::object().set("kind", "regular").set("H", o.H).set("T", o.T))
      .set("H_compared", H_compared)
      .set("scene", o.scene)
      .set("scene_edits", sets)
      .set("code_version", version)
      .set("executor", *executor)
      .set("C_opt", opt.C_opt)
      .set("P_opt", opt.P_opt)
      .set("rom_evaluations", opt.evaluations)
      .set("rom_optimise_seconds", rom_seconds)
      .set("points", pts)
      .set("sph_best_factor", points[best].factor)
      .set("sph_ranks_C_opt_best", ranks_best)
      .set("steady_from", steady)
      .set("window_before_steady", short_window)
      .set("rom_curve_C", curve_C)
      .set("rom_curve_P", curve_P_compared)
      .set("rom_curve_P_target_wave", curve_P)
      .set("wall_seconds", seconds_since(t_start));
  if (incident)
    j.set("incident",
          Json::object()
              .set("run", incident->file)
              .set("made_by_spotcheck", empty_tank.has_value())
              .set("reused", empty_tank && outcomes.back().reused)
              .set("gauge", gauge)
              .set("H", delivered.height)
              .set("window", std::vector<double>{delivered.window.begin, delivered.window.end})
              .set("periods", delivered.periods)
              .set("same_window_as_sph", same_window)
              .set("residual", delivered.residual));
  const std::string json = (fs::path(o.out) / "spotcheck.json").string();
  j.write(json);
  fmt::print("  wrote {}\n", json);
  // the same points as TOML, for `wec study accuracy` (which reads them back)
  {
    std::ofstream t((fs::path(o.out) / "spotcheck.toml").string());
    t << fmt::format(
             "# wec spotcheck result (see spotcheck.json)\ndevice = {}\nfidelity = \"{}\"\n",
             Json::quote(fs::absolute(o.device_file).string()), fid.name())
      << fmt::format("H = {:.10g}\nH_asked = {:.10g}\nT = {:.10g}\nC_opt = {:.10g}\n", H_compared,
                     o.H, o.T, opt.C_opt);
    t << "device_set = [";
    for (std::size_t i = 0; i < o.device_sets.size(); ++i)
      t << (i ? ", " : "") << Json::quote(o.device_sets[i]);
    t << "]\n";
    for (const auto& p : points)
      t << fmt::format(
          "[[points]]\nfactor = {:.10g}\nC = {:.10g}\nP_rom = {:.10g}\nP_sph = {:.10g}\n"
          "dp = {:.10g}\n",
          p.factor, p.C, p.P_rom, p.P_sph, p.dp);
  }
  if (!o.no_plot) {
    const std::string tool = find_plot_tool();
    const std::string png = (fs::path(o.out) / "spotcheck.png").string();
    if (tool.empty()) {
      fmt::print("  no plot: tools/plot_spotcheck.py not found (run it from the repository)\n");
    } else {
      std::fflush(nullptr);
      const int rc = std::system(
          fmt::format("/usr/bin/python3 '{}' '{}' --out '{}'", tool, json, png).c_str());
      if (rc != 0)
        fmt::print("  plot FAILED: /usr/bin/python3 {} {} --out {}\n", tool, json, png);
      else
        fmt::print("  wrote {}\n", png);
    }
  }
  return 0;
}

}  // namespace

void register_spotcheck_commands(CLI::App& app) {
  auto o = std::make_shared<SpotcheckOptions>();
  CLI::App* c = app.add_subcommand(
      "spotcheck", "ROM-optimal PTO damping checked with SPH at C_opt and multiples of it");
  c->add_option("device", o->device_file, "device file (TOML, see docs/DEVICE.md)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--scene", o->scene,
                "SPH scene: a hinged float with a linear PTO in a wave tank, waves from a piston "
                "paddle or a relaxation zone (e.g. cases/wavestar_pto_relax_2d.toml)")
      ->required()
      ->check(CLI::ExistingFile);
  c->add_option("--wave", o->wave, "wave kind (regular only)")->capture_default_str();
  c->add_option("--H", o->H, "wave height, m")->capture_default_str();
  c->add_option("--T", o->T, "wave period, s")->capture_default_str();
  add_number_list(c, "--factors", o->factors, "multiples of C_opt run in SPH (comma-separated)");
  c->add_option("--set", o->scene_sets,
                "scene edit for every SPH run (KEY=VALUE, e.g. domain.dp=0.1; "
                "bodies.NAME.key reaches a [[bodies]] element; see docs/CALIBRATION.md)");
  c->add_option("--device-set", o->device_sets, "override a device-file key: KEY=VALUE");
  c->add_option("--fidelity", o->fidelity, "ROM level (default: the device file's)");
  c->add_option("--end-time", o->end_time, "SPH end time, s (default: the scene's time.end)");
  c->add_option("--periods", o->periods, "wave periods averaged at the end of each SPH record")
      ->capture_default_str();
  c->add_option("--incident", o->incident,
                "an empty-tank run (folder or run.h5) of the same tank and wave: the ROM is "
                "driven by the wave height measured there at --gauge, the wave SPH delivers at "
                "the float (default: the empty tank made here, when the scene has a wave gauge "
                "at the float; else the asked H)");
  c->add_option("--gauge", o->gauge,
                "the wave gauge at the float position: of the --incident run, or of the scene, "
                "for the empty tank made here (default: the scene's surface_elevation probe "
                "within dp/2 of the float's axis)");
  c->add_flag("--no-incident", o->no_incident, "no empty-tank run: the ROM runs in the asked H");
  c->add_option("--float", o->float_body, "the scene's PTO body")->capture_default_str();
  c->add_option("--paddle", o->paddle, "the scene's wave paddle (scenes without a relaxation zone)")
      ->capture_default_str();
  c->add_option("--out", o->out, "result folder (spotcheck.json, spotcheck.png)")
      ->capture_default_str();
  c->add_option("--runs", o->runs, "SPH run folders (default OUT/runs); matching runs are reused");
  c->add_option("--threads", o->threads, "threads per SPH run")->capture_default_str();
  c->add_option("--jobs", o->jobs,
                "SPH runs made side by side, each its own process (jobs x threads = the "
                "cores: 3D runs scale x1.8-1.9 on 2 threads, docs/PERFORMANCE.md)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  c->add_flag("--no-run", o->no_run, "use only existing SPH runs; a missing run is an error");
  c->add_flag("--no-plot", o->no_plot, "skip the PNG");
  add_executor_options(c, o->executor);
  c->callback([o] {
    check_executor(o->executor, "spotcheck");
    try {
      spotcheck(*o);
    } catch (const calibration::RunsQueued& e) {
      end_with_runs_queued("spotcheck", e);
    } catch (const RunsStopped& e) {  // the runs checkpointed; exit as `wec run` does
      std::cerr << "wec spotcheck: " << e.what() << "\n";
      throw CLI::RuntimeError(128 + e.signal);
    } catch (const input::InputError& e) {
      std::cerr << "wec spotcheck: " << e.what() << "\n";
      throw CLI::RuntimeError(2);
    } catch (const toml::parse_error& e) {
      std::cerr << "wec spotcheck: " << e.what() << "\n";
      throw CLI::RuntimeError(2);
    } catch (const std::exception& e) {
      std::cerr << "wec spotcheck: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    }
  });
}

}  // namespace wec::cli
