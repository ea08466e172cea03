#include "calibration/run_store.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <deque>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <ostream>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "calibration/calibration_error.hpp"
#include "calibration/scene_edit.hpp"
#include "sph/scene/float_device.hpp"
#include "sph/scene/scene.hpp"

namespace wec::calibration {

namespace fs = std::filesystem;

namespace {

// A scene's text as `wec run` stores it: each float's device file written in.
std::string read_text(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw CalibrationError(fmt::format("{}: cannot open scene file", file));
  std::stringstream ss;
  ss << in.rdbuf();
  return sph::with_device_files_inline(ss.str(), file);
}

// TOML values equal as a scene reader sees them: an integer and a float of the same value are
// the same number (a scene edit `time.end=24` writes an integer where the file says 24.0).
bool same_value(const toml::node& a, const toml::node& b) {
  if (a.is_number() && b.is_number()) return a.value<double>() == b.value<double>();
  if (a.type() != b.type()) return false;
  if (const auto* ta = a.as_table()) {
    const auto& tb = *b.as_table();
    if (ta->size() != tb.size()) return false;
    for (const auto& [key, value] : *ta) {
      const toml::node* other = tb.get(key.str());
      if (!other || !same_value(value, *other)) return false;
    }
    return true;
  }
  if (const auto* aa = a.as_array()) {
    const auto& ab = *b.as_array();
    if (aa->size() != ab.size()) return false;
    for (std::size_t i = 0; i < aa->size(); ++i)
      if (!same_value(*aa->get(i), *ab.get(i))) return false;
    return true;
  }
  std::ostringstream sa, sb;  // strings, booleans, dates and times: their TOML text
  a.visit([&](const auto& v) { sa << v; });
  b.visit([&](const auto& v) { sb << v; });
  return sa.str() == sb.str();
}

// The reasons a stored run cannot stand for the planned one; empty when it can.
std::string mismatch(const RunRecord& rec, const std::string& scene_file,
                     const std::string& scene_text, double dp, bool same_commit,
                     const std::string& code_version) {
  if (!same_scene(rec.scene, scene_text))
    return fmt::format("it was made from a different scene than '{}'", scene_file);
  if (!same_version(rec.version, code_version, same_commit))
    return fmt::format("it was made by wec '{}', this is '{}'", rec.version, code_version);
  if (dp > 0 && std::abs(rec.dp - dp) > 1e-9 * dp)
    return fmt::format("its particle spacing is dp = {} m, the plan asks for {} m", rec.dp, dp);
  return {};
}

// The scene's text and code version can match while the code builds the scene into other
// particles (a changed generator: a finished run would be reused for a body it no longer
// builds). Only runs with a first snapshot carry the count.
std::string particle_mismatch(const RunRecord& rec, const std::string& scene_file) {
  if (rec.initial_particles == 0) return "";
  std::size_t built = 0;
  try {
    built = sph::load_scene(scene_file).simulation->particles().size();
  } catch (const std::exception& e) {
    return fmt::format("its scene no longer builds: {}", e.what());
  }
  if (built == rec.initial_particles) return "";
  return fmt::format(
      "it starts with {} particles where this code builds its scene into {} (the particle "
      "generation changed since)",
      rec.initial_particles, built);
}

// Runs made before a float took its numbers from its device (wec at e81b06c and older) stored
// them as body keys: radius, cylinder_height, sphere_centre, arm_hinge, mass, cog, inertia, the
// hinge again as the `point` of [bodies.hinge] or of a prescribed rotation, and the PTO's ends
// as `support` and `arm_point`, points of the scene's dim components. `scene` with its floats'
// device tables spelled that way, so that such a run compares with it by its values.
toml::table floats_spelled_before_devices(toml::table scene) {
  const bool two_d = scene["domain"]["dim"].value_or(0) == 2;
  auto* bodies = scene["bodies"].as_array();
  if (!bodies) return scene;
  for (auto& b : *bodies) {
    auto* body = b.as_table();
    if (!body || (*body)["shape"].value_or(std::string()) != "float") continue;
    const toml::table* device = (*body)["device"].as_table();
    if (!device) continue;
    // a value of the device as the body key `key` of `into` (unless `into` gives it already)
    auto put = [&](toml::table& into, const char* key, const char* device_key, bool point) {
      const toml::node* v = device->get(device_key);
      if (!v || into.contains(key)) return;
      const toml::array* a = v->as_array();
      if (point && two_d && a && a->size() == 3) {
        toml::array xz;
        xz.push_back(*a->get(0));
        xz.push_back(*a->get(2));
        into.insert(key, std::move(xz));
      } else {
        into.insert(key, *v);
      }
    };
    toml::table& f = *body;
    put(f, "radius", "radius", false);
    put(f, "cylinder_height", "cylinder_height", false);
    put(f, "sphere_centre", "sphere_centre", true);
    put(f, "arm_hinge", "hinge", true);
    put(f, "mass", "mass", false);
    put(f, "cog", "cog", true);
    put(f, "inertia", "inertia_cog", false);
    const std::string motion = f["motion"].value_or(std::string("fixed"));
    if (auto* h = f["hinge"].as_table(); h && motion == "hinge") put(*h, "point", "hinge", true);
    if (auto* p = f["prescribed"].as_table();
        p && motion == "prescribed" && (*p)["kind"].value_or(std::string()) == "rotation")
      put(*p, "point", "hinge", true);
    if (auto* pto = f["pto"].as_table();
        pto && (*pto)["kind"].value_or(std::string("linear")) == "linear") {
      put(*pto, "support", "pto_fixed", true);
      put(*pto, "arm_point", "pto_arm", true);
    }
    f.erase("device");
  }
  return scene;
}

}  // namespace

bool same_scene(const std::string& stored, const std::string& file_text) {
  if (stored == file_text) return true;
  if (stored.find("# --set ") != std::string::npos) return false;
  try {
    const toml::table was = toml::parse(std::string_view(stored));
    const toml::table now = toml::parse(std::string_view(file_text));
    return same_value(was, now) || same_value(was, floats_spelled_before_devices(now));
  } catch (const toml::parse_error&) {
    return false;
  }
}

bool same_version(const std::string& stored, const std::string& current, bool same_commit) {
  if (stored == current) return true;
  if (same_commit) return false;
  return stored.substr(0, stored.find(' ')) == current.substr(0, current.find(' '));
}

std::string last_lines(const std::string& file, std::size_t n) {
  std::ifstream in(file);
  std::deque<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
    if (lines.size() > n) lines.pop_front();
  }
  std::string out;
  for (const auto& l : lines) out += "\n    " + l;
  return out;
}

RunState run_state(const std::string& scene_file, const std::string& directory, double dp,
                   bool same_commit, const std::string& code_version, RunRecord& record,
                   std::string& why) {
  const std::string h5 = (fs::path(directory) / "run.h5").string();
  if (!fs::exists(h5)) return RunState::absent;
  record = read_run_record(h5);
  why = mismatch(record, scene_file, read_text(scene_file), dp, same_commit, code_version);
  if (why.empty()) why = particle_mismatch(record, scene_file);
  if (!why.empty()) return RunState::mismatched;
  if (record.finished()) return RunState::finished;
  // stopped before its end: killed (no summary) or stopped by a signal (end_time short)
  return fs::exists(fs::path(directory) / "checkpoint.h5") ? RunState::resumable
                                                           : RunState::unfinished;
}

std::string cannot_reuse(const std::string& label, const std::string& directory,
                         const std::string& why) {
  return fmt::format(
      "run {}: {} cannot be reused: {}; remove that folder to rerun it, or point the runs folder "
      "elsewhere",
      label, (fs::path(directory) / "run.h5").string(), why);
}

RunRecord obtain_run(const std::string& label, const std::string& scene_file,
                     const std::string& directory, double dp, bool same_commit,
                     const RunLauncher& launcher, const std::string& code_version,
                     std::ostream& log, bool* reused) {
  const std::string h5 = (fs::path(directory) / "run.h5").string();
  const std::string scene_text = read_text(scene_file);
  RunRecord rec;
  std::string why;
  const RunState state = run_state(scene_file, directory, dp, same_commit, code_version, rec, why);
  const double stopped_at = rec.time.empty() ? 0.0 : rec.time.back();
  bool resume = false;
  switch (state) {
    case RunState::mismatched:
      throw CalibrationError(cannot_reuse(label, directory, why));
    case RunState::finished:
      if (reused) *reused = true;
      log << fmt::format("  {:<24} reused  {}\n", label, h5);
      return rec;
    case RunState::unfinished:
      throw CalibrationError(fmt::format(
          "run {}: {} is unfinished (stopped at t = {:.4g} s) and there is no checkpoint to "
          "continue it from; remove that folder to rerun it",
          label, h5, stopped_at));
    case RunState::resumable:
      if (!launcher)
        throw CalibrationError(
            fmt::format("run {}: {} is unfinished and running SPH was not allowed", label, h5));
      resume = true;
      log << fmt::format("  {:<24} resuming wec run {} --resume {} (stopped at t = {:.4g} s)\n",
                         label, scene_file, directory, stopped_at)
          << std::flush;
      break;
    case RunState::absent:
      if (!launcher)
        throw CalibrationError(
            fmt::format("run {}: {} does not exist and running SPH was not allowed", label, h5));
      log << fmt::format("  {:<24} running wec run {} --out {}\n", label, scene_file, directory)
          << std::flush;
      break;
  }
  launcher(scene_file, directory, resume);
  if (!fs::exists(h5))
    throw CalibrationError(
        fmt::format("run {}: the SPH run finished without writing {}", label, h5));
  rec = read_run_record(h5);
  why = mismatch(rec, scene_file, scene_text, dp, same_commit, code_version);
  if (!why.empty())
    throw CalibrationError(
        fmt::format("run {}: the run just made does not match the plan: {}", label, why));
  if (std::isnan(rec.wall_seconds))
    throw CalibrationError(
        fmt::format("run {}: the SPH run ended without its end-of-run summary in {}", label, h5));
  if (!rec.finished())
    throw CalibrationError(
        fmt::format("run {}: the SPH run stopped at t = {:.4g} s of {:.4g} s ({})", label,
                    rec.end_time, rec.target_end_time, h5));
  if (reused) *reused = false;
  return rec;
}

std::string run_scene_file(const CalibrationPlan& plan, const PlannedRun& run) {
  std::vector<std::string> edits = plan.scene_edits;
  edits.insert(edits.end(), run.scene_edits.begin(), run.scene_edits.end());
  if (edits.empty()) return run.scene;
  const std::string file =
      (fs::path(plan.runs_directory) / "scenes" / (run.name + ".toml")).string();
  write_if_changed(file, edited_scene_text(run.scene, edits));
  return file;
}

namespace {

// Label, scene file and folder of each planned run; writes the derived scene files.
std::vector<RunRequest> plan_requests(const CalibrationPlan& plan) {
  std::vector<RunRequest> requests;
  for (const auto& run : plan.runs)
    requests.push_back({fmt::format("'{}' ({})", run.name, run.where), run_scene_file(plan, run),
                        (fs::path(plan.runs_directory) / run.name).string()});
  return requests;
}

}  // namespace

std::vector<RunOutcome> obtain_runs_side_by_side(const std::vector<RunRequest>& requests, int jobs,
                                                 double dp, bool same_commit,
                                                 const RunLauncher& launcher,
                                                 const std::string& code_version,
                                                 std::ostream& log) {
  std::vector<RunOutcome> out(requests.size());
  std::mutex log_mutex;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::vector<std::exception_ptr> errors(requests.size());
  auto work = [&] {
    for (std::size_t i = next++; i < requests.size() && !failed; i = next++) {
      const RunRequest& r = requests[i];
      std::ostringstream msg;
      auto say = [&] {
        const std::lock_guard lock(log_mutex);
        log << msg.str() << std::flush;
        msg.str("");
      };
      const RunLauncher logged_launcher =
          launcher
              ? RunLauncher([&](const std::string& scene, const std::string& dir, bool resume) {
                  say();  // "running ..." before the run, not after it
                  launcher(scene, dir, resume);
                })
              : RunLauncher{};
      try {
        out[i].record = obtain_run(r.label, r.scene_file, r.directory, dp, same_commit,
                                   logged_launcher, code_version, msg, &out[i].reused);
      } catch (...) {
        errors[i] = std::current_exception();
        failed = true;
      }
      say();
    }
  };
  const std::size_t n =
      std::min<std::size_t>(std::max(jobs, 1), std::max<std::size_t>(requests.size(), 1));
  std::vector<std::thread> pool;
  for (std::size_t j = 1; j < n; ++j) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

std::vector<ObtainedRun> obtain_runs_by(const CalibrationPlan& plan, const BatchRunner& batch,
                                        const std::string& code_version, std::ostream& log) {
  const std::vector<RunRequest> requests = plan_requests(plan);  // before any job starts
  auto outcomes = batch(requests, plan.dp, plan.same_commit, code_version, log);
  std::vector<ObtainedRun> out(plan.runs.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = {&plan.runs[i], requests[i].directory, outcomes[i].reused,
              std::move(outcomes[i].record)};
  return out;
}

std::vector<ObtainedRun> obtain_runs(const CalibrationPlan& plan, const RunLauncher& launcher,
                                     const std::string& code_version, std::ostream& log) {
  const BatchRunner local = [&](const std::vector<RunRequest>& requests, double dp,
                                bool same_commit, const std::string& version, std::ostream& l) {
    return obtain_runs_side_by_side(requests, plan.jobs, dp, same_commit, launcher, version, l);
  };
  return obtain_runs_by(plan, local, code_version, log);
}

std::vector<ObtainedRun> finished_runs(const CalibrationPlan& plan, const std::string& code_version,
                                       std::ostream& log, std::vector<std::string>& missing) {
  const std::vector<RunRequest> requests = plan_requests(plan);
  std::vector<ObtainedRun> out;
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const RunRequest& r = requests[i];
    ObtainedRun o{&plan.runs[i], r.directory, false, {}};
    try {
      o.record = obtain_run(r.label, r.scene_file, r.directory, plan.dp, plan.same_commit,
                            RunLauncher{}, code_version, log, &o.reused);
      out.push_back(std::move(o));
    } catch (const CalibrationError& e) {
      missing.push_back(e.what());
    }
  }
  return out;
}

}  // namespace wec::calibration
