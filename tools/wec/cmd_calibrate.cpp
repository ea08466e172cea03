// `wec calibrate PLAN.toml`: the SPH runs a plan names (reused or run now), the fits, and the
// calibrated device file with its provenance. Poor fits stop the command before anything is
// written unless --accept-poor is given (then they are listed in the file's provenance).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "calibration/calibrate.hpp"
#include "calibration/calibration_error.hpp"
#include "calibration/device_body_model.hpp"
#include "calibration/scene_edit.hpp"
#include "common/input/parameter_dictionary.hpp"
#include "rom/device_file.hpp"
#include "sph/version.hpp"
#include "tools/wec/child_stop.hpp"
#include "tools/wec/commands.hpp"
#include "tools/wec/executor.hpp"

namespace wec::cli {

namespace {

struct CalibrateOptions {
  std::string plan;
  std::vector<std::string> overrides;
  bool no_run = false;
  bool preview = false;
  bool accept_poor = false;
  int threads = 0;
  int jobs = 0;
  ExecutorOptions executor;
};

// The fits of the runs that have finished, while the others are still to come; writes nothing.
int preview(const CalibrateOptions& o, const calibration::CalibrationPlan& plan,
            const rom::Device& device, const std::string& version) {
  std::vector<std::string> missing;
  const auto runs = calibration::finished_runs(plan, version, std::cout, missing);
  std::cout << fmt::format("preview: {} of {} runs finished\n", runs.size(), plan.runs.size());
  for (const auto& m : missing) std::cout << "  not yet: " << m << "\n";
  if (runs.empty()) return 1;
  const auto body = calibration::body_model_of(device);
  calibration::CalibrationResult result;
  try {
    result = calibration::calibrate(plan, runs, body, version);
  } catch (const calibration::AddedStiffnessUnderdetermined& e) {
    // ΔK needs forced runs at two periods: until they are in, fit without it rather than nothing
    std::cout << fmt::format("preview: {}; fitted with added stiffness 0 until they are in\n",
                             e.what());
    calibration::CalibrationPlan without = plan;
    without.added_stiffness = calibration::AddedStiffnessSource::none;
    result = calibration::calibrate(without, runs, body, version);
  }
  std::cout << calibration::calibration_summary(result);
  std::cout << fmt::format("preview of {}: nothing written{}\n", o.plan,
                           missing.empty() ? " (every run is there: run without --preview)" : "");
  return 0;
}

int calibrate(const CalibrateOptions& o) {
  // the same text `wec run` stores in run.h5, so same_commit compares like with like
  const std::string version = wec::version_string();
  calibration::CalibrationPlan plan = calibration::read_calibration_plan(o.plan, o.overrides);
  if (o.jobs > 0) plan.jobs = o.jobs;
  // the starting device, with the plan's edits (e.g. the SPH tank's water depth)
  const rom::Device device = rom::read_device_file(plan.device, plan.device_edits);
  std::cout << fmt::format("wec calibrate {}: {} runs at dp = {} m in {}\n", o.plan,
                           plan.runs.size(), plan.dp, plan.runs_directory);
  if (o.preview) return preview(o, plan, device, version);
  const auto executor = std::make_shared<std::string>();
  const auto runs = calibration::obtain_runs_by(
      plan,
      batch_runner(o.executor, o.no_run, plan.jobs, o.threads ? o.threads : plan.threads,
                   "calibrate", executor),
      version, std::cout);
  const auto result =
      calibration::calibrate(plan, runs, calibration::body_model_of(device), version);
  std::cout << calibration::calibration_summary(result);
  if (!result.problems.empty() && !o.accept_poor) {
    std::cerr << fmt::format(
        "wec calibrate: {} poor fit(s), listed above as POOR FIT; nothing written (rerun with "
        "--accept-poor to write {} with the problems in its provenance)\n",
        result.problems.size(), plan.output);
    return 1;
  }
  const std::string text = calibration::calibrated_device_text(
      plan, result, "wec calibrate " + o.plan, version, *executor);
  calibration::write_text_file(plan.output, text);
  rom::read_device_file(plan.output);  // what was written must read back as a device file
  std::cout << fmt::format("wrote {}\n", plan.output);
  return result.problems.empty() ? 0 : 1;
}

}  // namespace

void register_calibration_commands(CLI::App& app) {
  auto opts = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate", "Identify the ROM from SPH runs named in a plan and write a device file");
  cmd->add_option("plan", opts->plan, "calibration plan (TOML, see docs/CALIBRATION.md)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", opts->overrides, "override a plan key: KEY=VALUE (repeatable)");
  cmd->add_flag("--no-run", opts->no_run, "use only existing runs; a missing run is an error");
  cmd->add_flag(
      "--preview", opts->preview,
      "fit the runs that have finished and print the fits; runs no SPH, writes no device file");
  cmd->add_flag("--accept-poor", opts->accept_poor,
                "write the device file even when fits are poor (listed in its provenance)");
  cmd->add_option("--threads", opts->threads, "threads for the SPH runs (default: the plan's)");
  cmd->add_option("--jobs", opts->jobs,
                  "SPH runs made side by side, each its own process (default: the plan's "
                  "sph.jobs, else 1)")
      ->check(CLI::Range(1, 1024));
  add_executor_options(cmd, opts->executor);
  cmd->callback([opts] {
    check_executor(opts->executor, "calibrate");
    int rc = 0;
    try {
      rc = calibrate(*opts);
    } catch (const calibration::RunsQueued& e) {
      end_with_runs_queued("calibrate", e);
    } catch (const RunsStopped& e) {  // the runs checkpointed; exit as `wec run` does
      std::cerr << "wec calibrate: " << e.what() << "\n";
      throw CLI::RuntimeError(128 + e.signal);
    } catch (const input::InputError& e) {
      std::cerr << e.what() << "\n";
      throw CLI::RuntimeError(2);
    } catch (const std::exception& e) {
      std::cerr << "wec calibrate: " << e.what() << "\n";
      throw CLI::RuntimeError(1);
    }
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace wec::cli
