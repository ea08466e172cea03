#include "calibration/run_store.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "calibration/calibration_error.hpp"

namespace wec::calibration {

namespace fs = std::filesystem;

namespace {

std::string read_text(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw CalibrationError(fmt::format("{}: cannot open scene file", file));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The reasons a stored run cannot stand for the planned one; empty when it can.
std::string mismatch(const RunRecord& rec, const PlannedRun& run, const std::string& scene_text,
                     const CalibrationPlan& plan, const std::string& code_version) {
  if (!same_scene(rec.scene, scene_text))
    return fmt::format("it was made from a different scene than '{}'", run.scene);
  if (!same_version(rec.version, code_version, plan.same_commit))
    return fmt::format("it was made by wec '{}', this is '{}'", rec.version, code_version);
  if (std::abs(rec.dp - plan.dp) > 1e-9 * plan.dp)
    return fmt::format("its particle spacing is dp = {} m, the plan asks for {} m", rec.dp,
                       plan.dp);
  return {};
}

}  // namespace

bool same_scene(const std::string& stored, const std::string& file_text) {
  if (stored == file_text) return true;
  if (stored.find("# --set ") != std::string::npos) return false;
  try {
    return toml::parse(std::string_view(stored)) == toml::parse(std::string_view(file_text));
  } catch (const toml::parse_error&) {
    return false;
  }
}

bool same_version(const std::string& stored, const std::string& current, bool same_commit) {
  if (stored == current) return true;
  if (same_commit) return false;
  return stored.substr(0, stored.find(' ')) == current.substr(0, current.find(' '));
}

std::vector<ObtainedRun> obtain_runs(const CalibrationPlan& plan, const RunLauncher& launcher,
                                     const std::string& code_version, std::ostream& log) {
  std::vector<ObtainedRun> out;
  for (const auto& run : plan.runs) {
    ObtainedRun o;
    o.planned = &run;
    o.directory = (fs::path(plan.runs_directory) / run.name).string();
    const std::string h5 = (fs::path(o.directory) / "run.h5").string();
    const std::string scene_text = read_text(run.scene);
    if (fs::exists(h5)) {
      o.record = read_run_record(h5);
      const std::string why = mismatch(o.record, run, scene_text, plan, code_version);
      if (!why.empty())
        throw CalibrationError(fmt::format(
            "run '{}' ({}): {} cannot be reused: {}; remove that folder to rerun it, or point "
            "calibration.runs elsewhere",
            run.name, run.where, h5, why));
      o.reused = true;
      log << fmt::format("  {:<24} reused  {}\n", run.name, h5);
    } else {
      if (!launcher)
        throw CalibrationError(
            fmt::format("run '{}' ({}): {} does not exist and running SPH was not allowed",
                        run.name, run.where, h5));
      log << fmt::format("  {:<24} running wec run {} --out {}\n", run.name, run.scene, o.directory)
          << std::flush;
      launcher(run.scene, o.directory);
      if (!fs::exists(h5))
        throw CalibrationError(
            fmt::format("run '{}': the SPH run finished without writing {}", run.name, h5));
      o.record = read_run_record(h5);
      const std::string why = mismatch(o.record, run, scene_text, plan, code_version);
      if (!why.empty())
        throw CalibrationError(
            fmt::format("run '{}': the run just made does not match the plan: {}", run.name, why));
    }
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace wec::calibration
