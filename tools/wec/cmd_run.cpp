// `wec run SCENE.toml`: validate a scene, run the SPH simulation with progress lines, write
// DIR/run.h5 + run.xmf (docs/OUTPUT.md), checkpoint periodically and on SIGINT/SIGTERM, resume.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "common/input/parameter_dictionary.hpp"
#include "sph/io/checkpoint.hpp"
#include "sph/io/progress.hpp"
#include "sph/io/run_writer.hpp"
#include "sph/io/stop_request.hpp"
#include "sph/scene/float_device.hpp"
#include "sph/scene/scene.hpp"
#include "sph/version.hpp"
#include "tools/wec/commands.hpp"

namespace wec::cli {

namespace {

namespace io = wec::sph::io;

struct RunOptions {
  std::string scene;
  std::string out;
  std::string resume;
  int threads = 0;
  double end_time = 0.0;
  bool quiet = false;
  std::vector<std::string> set;
};

// The next multiple of `interval` strictly after t (output times sit on a fixed grid, so a
// resumed run writes rows at the same times as an uninterrupted one).
double next_on_grid(double t, double interval) {
  return (std::floor(t / interval * (1.0 + 1e-12) + 1e-9) + 1.0) * interval;
}

io::Checkpoint to_checkpoint(const sph::SimulationState& s) {
  io::Checkpoint c;
  c.time = s.time;
  c.step = s.step;
  c.reals = s.reals;
  c.integers = s.integers;
  return c;
}
sph::SimulationState from_checkpoint(const io::Checkpoint& c) {
  sph::SimulationState s;
  s.time = c.time;
  s.step = c.step;
  s.reals = c.reals;
  s.integers = c.integers;
  return s;
}

// A word as the shell reads it back: quoted when it holds anything but safe characters.
std::string shell_word(const std::string& w) {
  if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_-+=.,/:@%") == std::string::npos)
    return w;
  std::string q = "'";
  for (const char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The scene a resumed run continues: the one it was made from, rebuilt from the text DIR/run.h5
// stored (the file's text and its --set edits), so neither needs giving again. --set edits given
// with --resume must be the run's own; a scene file changed since is noted, not used.
sph::Scene scene_to_resume(const RunOptions& opt) {
  const std::string stored = io::stored_scene_text(opt.resume);
  const input::StoredText made = input::split_stored_text(stored);
  if (!opt.set.empty() && opt.set != made.edits) {
    std::string with;
    for (const auto& e : made.edits) with += " --set " + shell_word(e);
    throw input::InputError(fmt::format(
        "--resume {}: the run was made with {}; give those --set edits or none (the scene is "
        "rebuilt from {}/run.h5)",
        opt.resume, with.empty() ? "no --set edits" : "the edits" + with, opt.resume));
  }
  std::ifstream in(opt.scene);
  std::stringstream now;
  now << in.rdbuf();
  if (!in || sph::with_device_files_inline(now.str(), opt.scene) != made.text)
    std::fprintf(stderr,
                 "wec run: note: %s %s; the run continues with the scene it was made from "
                 "(stored in %s/run.h5)\n",
                 opt.scene.c_str(), in ? "has changed since the run was made" : "cannot be read",
                 opt.resume.c_str());
  return sph::load_stored_scene(stored, opt.scene);
}

int run_scene(const RunOptions& opt) {
  // from the start, so a stop while a large scene is built still ends the run cleanly
  io::install_stop_handlers();
  // ---- validate everything before any work ----
  sph::Scene scene;
  try {
    scene = opt.resume.empty() ? sph::load_scene(opt.scene, opt.set) : scene_to_resume(opt);
  } catch (const input::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  const double end_time = opt.end_time > 0.0 ? opt.end_time : scene.end_time;
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  const int threads = omp_get_max_threads();
  const std::string dir =
      !opt.resume.empty()
          ? opt.resume
          : (!opt.out.empty() ? opt.out
                              : "out/" + std::filesystem::path(opt.scene).stem().string());
  sph::Simulation& sim = *scene.simulation;
  const auto& settings = sim.settings();
  const auto probe_channels = scene.probes.channels();
  const auto& out = scene.output;

  if (io::stop_requested()) {  // before anything is written: the folder stays as it was
    std::printf("Stopped by signal %d before the run began; nothing was written\n",
                io::stop_signal());
    return 128 + io::stop_signal();
  }

  // ---- output: a new run, or the continuation of one ----
  double next_series = 0.0, next_snapshot = 0.0;
  // wall time of the sittings before this one (a resumed run reports its whole cost)
  double wall_before = 0.0;
  std::optional<io::RunWriter> writer;
  const double t_start_run = [&] {
    if (opt.resume.empty()) {
      io::RunInfo info{scene.text, wec::version_string(), settings.dim,     settings.dp,
                       settings.h, settings.eos.c0,       settings.eos.rho0};
      std::vector<io::Channel> channels;
      for (const auto& c : probe_channels) channels.push_back({c.name, c.units});
      writer.emplace(io::RunWriter::create(dir, info, channels));
      return 0.0;
    }
    const io::Checkpoint ck = io::read_checkpoint(dir);
    sim.restore(from_checkpoint(ck));
    next_series = ck.reals.at("output.next_series").at(0);
    next_snapshot = ck.reals.at("output.next_snapshot").at(0);
    if (auto it = ck.reals.find("output.wall_seconds"); it != ck.reals.end() && !it->second.empty())
      wall_before = it->second[0];
    writer.emplace(io::RunWriter::resume(dir, ck.time));
    // a run continued by other code names every version that made it (a strict calibration
    // plan then does not take it for a run of one commit)
    const std::string made_by = writer->string_attribute("version");
    const std::string now = wec::version_string();
    if (made_by != now && !made_by.ends_with(" + " + now))
      writer->set_attribute("version", made_by + " + " + now);
    return ck.time;
  }();

  auto record = [&] {
    const double t = sim.time();
    if (t >= next_series) {
      const auto values = scene.probes.measure(sim);
      writer->append(t, values);
      next_series = next_on_grid(t, out.series_interval);
    }
    if (out.snapshot_interval > 0.0 && t >= next_snapshot) {
      const auto& p = sim.particles();
      const auto pressure = sim.pressures();
      std::vector<double> spacing(p.size());
      const sph::Resolution res = sim.settings().resolution();
      for (std::size_t i = 0; i < p.size(); ++i) spacing[i] = res.spacing(p.level[i]);
      const std::vector<long long> id(p.id.begin(), p.id.end());
      writer->write_snapshot({t, p.dim, p.size(), p.position.data(), p.velocity.data(),
                              p.density.data(), pressure.data(), p.kind.data(), spacing.data(),
                              id.data()});
      next_snapshot = next_on_grid(t, out.snapshot_interval);
    }
  };
  auto wall0 = std::chrono::steady_clock::now();
  auto checkpoint = [&] {
    writer->flush();
    io::Checkpoint ck = to_checkpoint(sim.save());
    ck.reals["output.next_series"] = {next_series};
    ck.reals["output.next_snapshot"] = {next_snapshot};
    ck.reals["output.wall_seconds"] = {
        wall_before +
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count()};
    io::write_checkpoint(dir, ck);
  };

  if (!opt.quiet)
    std::printf(
        "wec run %s: %dD, %zu particles (%zu fluid), dp = %g m, h = %g m, c0 = %.4g m/s, "
        "%s, %s%s; %d thread%s; output in %s/\n",
        opt.scene.c_str(), settings.dim, sim.particles().size(), sim.fluid_count(), settings.dp,
        settings.h, settings.eos.c0,
        ("density diffusion " + sph::to_string(settings.model.diffusion)).c_str(),
        ("viscosity " + sph::to_string(settings.model.viscosity)).c_str(),
        settings.symmetry_y ? fmt::format(", symmetry plane y = {:g} m (the half domain above it)",
                                          *settings.symmetry_y)
                                  .c_str()
                            : "",
        threads, threads == 1 ? "" : "s", dir.c_str());
  if (!opt.quiet && settings.levels > 1) {
    // variable resolution: the particles of each level
    const sph::Resolution res = settings.resolution();
    std::vector<std::size_t> count(settings.levels, 0);
    for (int l : sim.particles().level) ++count[l];
    std::string levels;
    for (int l = 0; l < settings.levels; ++l)
      levels += fmt::format("{}dp {:g} m: {} particles", l ? ", " : "", res.spacing(l), count[l]);
    std::printf("  variable resolution, %d levels (%s)\n", settings.levels, levels.c_str());
  }
  if (opt.resume.empty()) record();

  // ---- the run ----
  io::ProgressReporter progress(end_time, opt.quiet);
  wall0 = std::chrono::steady_clock::now();
  auto last_checkpoint = wall0;
  const long long step0 = sim.steps();
  int stopped_by = 0;
  while (sim.time() < end_time * (1.0 - 1e-12)) {
    sim.step();
    record();
    progress.update(sim.time(), sim.steps(), sim.last_dt(), sim.particles().size());
    if (io::stop_requested()) {
      stopped_by = io::stop_signal();
      break;
    }
    const auto now = std::chrono::steady_clock::now();
    if (out.checkpoint_interval > 0.0 &&
        std::chrono::duration<double>(now - last_checkpoint).count() >= out.checkpoint_interval) {
      checkpoint();
      last_checkpoint = now;
    }
  }
  progress.finish();
  checkpoint();  // always: a finished run can be continued with a later --end-time

  // ---- summary ----
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const long long steps = sim.steps() - step0;
  const double rate = wall > 0.0 ? static_cast<double>(steps) * sim.particles().size() / wall : 0.0;
  writer->set_attribute("end_time", sim.time());
  writer->set_attribute("target_end_time", end_time);  // end_time short of it: stopped early
  writer->set_attribute("steps", static_cast<double>(sim.steps()));
  writer->set_attribute("wall_seconds", wall_before + wall);  // every sitting of the run
  writer->set_attribute("threads", static_cast<double>(threads));
  writer->set_attribute("particle_steps_per_second", rate);
  if (settings.symmetry_y)  // fluid particles a step took through the plane, reflected back
    writer->set_attribute("symmetry_plane_crossings", static_cast<double>(sim.plane_crossings()));
  // where this sitting's step time went (sph::StepTimes), for benchmarks and slow-run questions
  const sph::StepTimes& parts = sim.step_times();
  const std::pair<const char*, double> phases[] = {{"neighbours", parts.neighbours},
                                                   {"rates", parts.rates},
                                                   {"integrate", parts.integrate},
                                                   {"bodies", parts.bodies},
                                                   {"effects", parts.effects}};
  std::string split;
  for (const auto& [name, seconds] : phases) {
    writer->set_attribute(fmt::format("step_seconds_{}", name), seconds);
    if (parts.total() > 0.0)
      split += fmt::format("{}{} {:.1f}%", split.empty() ? "" : ", ", name,
                           100.0 * seconds / parts.total());
  }
  writer->flush();
  const auto last = scene.probes.measure(sim);
  std::string finals;
  for (std::size_t k = 0; k < probe_channels.size() && k < 6; ++k)
    finals += fmt::format("{}{} = {:.5g} {}", k ? ", " : "", probe_channels[k].name, last[k],
                          probe_channels[k].units);
  std::printf(
      "%s %s from t = %.4g s to t = %.4g s in %lld steps (mean dt %.3g s) and %.1f s of wall "
      "time on %d thread%s: %.3g particle-steps/s with %zu particles. Wrote %s/run.h5 (%zu series "
      "rows, %zu snapshots), %s/run.xmf and %s/checkpoint.h5.%s%s\n",
      stopped_by ? "Stopped" : "Ran", opt.scene.c_str(), t_start_run, sim.time(), steps,
      steps > 0 ? (sim.time() - t_start_run) / static_cast<double>(steps) : 0.0, wall, threads,
      threads == 1 ? "" : "s", rate, sim.particles().size(), dir.c_str(), writer->rows(),
      writer->snapshots(), dir.c_str(), dir.c_str(),
      finals.empty() ? "" : " Last values: ", (finals + (finals.empty() ? "" : ".")).c_str());
  if (!opt.quiet && !split.empty())
    std::printf("Step time (%.1f s): %s.\n", parts.total(), split.c_str());
  if (stopped_by) {
    // the scene's --set edits come back from DIR/run.h5; an --end-time does not
    std::printf("Stopped by signal %d; continue with: wec run %s --resume %s%s\n", stopped_by,
                shell_word(opt.scene).c_str(), shell_word(dir).c_str(),
                opt.end_time > 0.0 ? fmt::format(" --end-time {}", opt.end_time).c_str() : "");
    return 128 + stopped_by;
  }
  return 0;
}

}  // namespace

void register_sph_commands(CLI::App& app) {
  auto opt = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand("run", "Run an SPH scene (TOML, docs/SCENES.md)");
  run->add_option("scene", opt->scene, "scene file")->required();
  run->add_option("--out", opt->out, "output directory (default out/<scene name>)");
  run->add_option("--threads", opt->threads, "OpenMP threads (default: all)")
      ->check(CLI::PositiveNumber);
  run->add_option("--end-time", opt->end_time, "simulated end time in s (default: time.end)")
      ->check(CLI::PositiveNumber);
  run->add_flag("--quiet", opt->quiet, "no progress lines");
  run->add_option("--set", opt->set,
                  "override a scene value, KEY=VALUE (e.g. domain.dp=0.002); repeatable")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  run->add_option("--resume", opt->resume,
                  "continue the run in DIR from its checkpoint, with the scene and --set edits "
                  "it was made with (stored in DIR/run.h5)");
  run->callback([opt] {
    int status = 0;
    try {
      status = run_scene(*opt);
    } catch (const input::InputError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      throw CLI::RuntimeError(2);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "wec run: %s\n", e.what());
      throw CLI::RuntimeError(1);
    }
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace wec::cli
