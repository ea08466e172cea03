#pragma once
// The runs of a batch (a calibration plan, a spot-check, a study) as one Slurm job array: each
// missing run one task, `wec run SCENE --out DIR --threads $SLURM_CPUS_PER_TASK` (or `--resume
// DIR` when DIR holds a checkpoint: a task stopped at its time limit or by scancel continues
// where it was), its output appended to DIR/run.log as with local runs. The same scene file and
// the same `wec run` make the same run.h5 as a local run, so what is fitted from them is the same.
//
// State between invocations lives in the run folders: DIR/slurm_task names the task that makes
// the run (JOBID_TASKID). A later invocation waits for a task still in the queue, collects a run
// whose task finished it, and resubmits one whose task failed, was cancelled or ran out of time
// (no resubmission of a run still queued or running). The job scripts and Slurm's own output are
// in <runs>/slurm/.
#include <functional>
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

#include "calibration/run_store.hpp"

namespace wec::calibration {

struct SlurmOptions {
  std::string wec;          // the wec executable the tasks run (absolute: tasks run elsewhere)
  std::string sbatch_args;  // extra sbatch arguments (partition, time, account), shell words
  int cpus_per_task = 1;    // --cpus-per-task unless sbatch_args has its own; = wec run --threads
  bool wait = true;         // false: submit, report and throw RunsQueued
  double poll_seconds = 15.0;  // between squeue polls while waiting
  std::string job_name = "wec";
  // Polled while waiting: a non-zero answer (the stop signal that came, e.g. SIGTERM) ends the
  // wait. The tasks are Slurm's, not children of this process: they go on, and RunsQueued says
  // which and how to cancel them. Empty: the wait ends only when the tasks do.
  std::function<int()> stop_signal;
};

// Thrown by obtain_runs_slurm when it returns without waiting (SlurmOptions::wait false), or
// stops waiting at a stop signal (`signal`, else 0), while runs are queued or running: its
// message says which, what to run later and how to cancel them.
struct RunsQueued : std::runtime_error {
  explicit RunsQueued(const std::string& what, int sig = 0)
      : std::runtime_error(what), signal(sig) {}
  int signal;
};

// The first of sbatch, squeue, scancel that is not on PATH; empty when all are.
std::string missing_slurm_command();

// The job array script of `tasks` (one task per request, in order): what sbatch is given.
std::string job_array_script(const std::vector<RunRequest>& tasks, const SlurmOptions& options,
                             const std::string& slurm_dir);

// Every request's outcome, in order, as obtain_runs_side_by_side: runs that exist, match and
// finished are reused; the rest (missing, resumable, or left unfinished by a task of an earlier
// submission) are made by one job array, waited for with a progress line per change
// ("slurm: 2 done, 1 running, 5 pending, 0 failed of 8"), then read. A mismatched run stops the
// command before anything is submitted. Throws CalibrationError naming each run a task left
// unfinished (its state, the end of its log, and that rerunning resubmits it), and RunsQueued
// when not waiting. `description` gets the executor line for the provenance.
std::vector<RunOutcome> obtain_runs_slurm(const std::vector<RunRequest>& requests, double dp,
                                          bool same_commit, const SlurmOptions& options,
                                          const std::string& code_version, std::ostream& log,
                                          std::string* description = nullptr);

}  // namespace wec::calibration
