#pragma once
// `--executor local|slurm` and its options, for every command that makes SPH runs (calibrate,
// spotcheck, study accuracy): where the missing runs of the command are made. local: `wec run`
// child processes on this machine (--jobs side by side, sph_launcher.hpp); slurm: one job array
// of them (calibration/slurm_executor.hpp), waited for, or left queued with --no-wait. Either way
// the command then reads the same run.h5 files and computes the same results.
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "calibration/run_store.hpp"
#include "calibration/slurm_executor.hpp"
#include "tools/wec/child_stop.hpp"
#include "tools/wec/sph_launcher.hpp"

namespace wec::cli {

struct ExecutorOptions {
  std::string kind = "local";
  std::string sbatch;
  bool no_wait = false;
  double poll = 15.0;
};

inline void add_executor_options(CLI::App* c, ExecutorOptions& o) {
  c->add_option("--executor", o.kind,
                "where missing SPH runs are made: local (processes here, --jobs at a time) or "
                "slurm (one job array, one task per run; docs/CALIBRATION.md)")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  c->add_option("--sbatch", o.sbatch,
                "extra sbatch arguments for --executor slurm, e.g. \"--partition=cpu "
                "--time=12:00:00 --account=proj\" (--cpus-per-task here sets the runs' threads)");
  c->add_flag("--no-wait", o.no_wait,
              "--executor slurm: submit the job array and return; the same command run again "
              "collects the finished runs and resubmits the failed ones");
  c->add_option("--poll", o.poll, "seconds between squeue polls (--executor slurm)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

// Before any work: --executor slurm without Slurm installed is one line and exit 2, as are the
// Slurm options without it.
inline void check_executor(const ExecutorOptions& o, const std::string& command) {
  auto fail = [&](const std::string& why) {
    std::cerr << fmt::format("wec {}: {}\n", command, why);
    throw CLI::RuntimeError(2);
  };
  if (o.kind != "slurm") {
    if (o.no_wait) fail("--no-wait needs --executor slurm");
    if (!o.sbatch.empty()) fail("--sbatch needs --executor slurm");
    return;
  }
  const std::string missing = calibration::missing_slurm_command();
  if (!missing.empty())
    fail(
        fmt::format("--executor slurm: '{}' is not on PATH (Slurm is not installed here; "
                    "tools/slurm_local.sh installs and starts a one-node Slurm)",
                    missing));
}

// How a batch command ends when runs are left in Slurm: --no-wait's report on stdout (exit 0),
// a stop's on stderr with 128 + the signal, as `wec run`.
inline void end_with_runs_queued(const std::string& command, const calibration::RunsQueued& e) {
  (e.signal ? std::cerr : std::cout) << "wec " << command << ": " << e.what() << "\n";
  if (e.signal) throw CLI::RuntimeError(128 + e.signal);
}

// The runner of the command's SPH batch. `no_run`: existing runs only (a missing one is an
// error), whatever the executor. `threads`: per run (0: wec run's default; with Slurm 1, or the
// --cpus-per-task of --sbatch). `description` (kept alive by the caller) gets the provenance's
// executor line once the batch has run.
inline calibration::BatchRunner batch_runner(const ExecutorOptions& o, bool no_run, int jobs,
                                             int threads, const std::string& command,
                                             std::shared_ptr<std::string> description) {
  if (no_run || o.kind != "slurm") {
    *description =
        no_run ? "none: --no-run, existing runs only"
               : fmt::format("local: `wec run` processes on this machine, up to {} side by side{}",
                             std::max(jobs, 1),
                             threads > 0 ? fmt::format(", --threads {}", threads) : "");
    const calibration::RunLauncher launcher =
        no_run ? calibration::RunLauncher{} : sph_launcher(threads);
    return [jobs, launcher](const std::vector<calibration::RunRequest>& requests, double dp,
                            bool same_commit, const std::string& version, std::ostream& log) {
      return calibration::obtain_runs_side_by_side(requests, jobs, dp, same_commit, launcher,
                                                   version, log);
    };
  }
  calibration::SlurmOptions s;
  s.wec = own_executable();
  s.sbatch_args = o.sbatch;
  s.cpus_per_task = threads > 0 ? threads : 1;
  s.wait = !o.no_wait;
  s.poll_seconds = o.poll;
  s.job_name = "wec-" + command;
  s.stop_signal = [] { return stop_signal_received(); };
  return [s, description](const std::vector<calibration::RunRequest>& requests, double dp,
                          bool same_commit, const std::string& version, std::ostream& log) {
    pass_stop_signals_to_children();  // a stop ends the wait (RunsQueued), the tasks go on
    return calibration::obtain_runs_slurm(requests, dp, same_commit, s, version, log,
                                          description.get());
  };
}

}  // namespace wec::cli
