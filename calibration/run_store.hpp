#pragma once
// Finds or makes the SPH runs of a plan: <runs>/<name>/run.h5 is reused when its scene is the
// plan's scene file and its code version and resolution match; a missing run is made by the
// launcher (`wec run SCENE --out DIR` from the CLI). A run whose scene, version or resolution
// does not match is an error: the calibration never mixes runs silently.
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "calibration/calibration_plan.hpp"
#include "calibration/run_record.hpp"

namespace wec::calibration {

// Runs the SPH solver on `scene` with output folder `out_dir` (blocking); throws on failure.
// `resume`: continue the interrupted run in `out_dir` from its checkpoint instead.
using RunLauncher =
    std::function<void(const std::string& scene, const std::string& out_dir, bool resume)>;

struct ObtainedRun {
  const PlannedRun* planned = nullptr;
  std::string directory;
  bool reused = false;  // found on disk (else made now)
  RunRecord record;
};

// Scenes match when the texts are equal, or when both parse as TOML to equal tables (comments
// and layout may differ; an integer equals a float of the same value) and the stored text
// carries no `--set` overrides. A run stored before floats took their numbers from a device
// (e81b06c and older: body keys radius, ..., arm_hinge, mass, cog, inertia and the hinge and PTO
// points) matches a scene whose float's device has those numbers.
bool same_scene(const std::string& stored, const std::string& file_text);

// Code versions match when equal, or (same_commit false) when the release parts before the
// first space are equal ("0.1.0 (commit abc)" vs "0.1.0 (commit def)").
bool same_version(const std::string& stored, const std::string& current, bool same_commit);

// What DIR/run.h5 is to a planned run (read_run_record's errors pass through).
enum class RunState {
  absent,      // no DIR/run.h5
  mismatched,  // made from another scene, by another version or at another dp (`why` says)
  finished,    // matches and reached its end: reused
  resumable,   // matches, stopped short of its end, DIR/checkpoint.h5 is there to continue from
  unfinished,  // matches, stopped short of its end, no checkpoint
};
// `record` gets the run's record when there is one; `why` the mismatch.
RunState run_state(const std::string& scene_file, const std::string& directory, double dp,
                   bool same_commit, const std::string& code_version, RunRecord& record,
                   std::string& why);
// The message for a mismatched run: the reason and what to do.
std::string cannot_reuse(const std::string& label, const std::string& directory,
                         const std::string& why);

// The last `n` lines of a text file (a run's log), each on a new indented line; empty when it
// cannot be read.
std::string last_lines(const std::string& file, std::size_t n);

// One run: DIR/run.h5 reused when it was made from `scene_text` by a matching version (and, when
// dp > 0, at that particle spacing), else made by `launcher` from `scene_file`. A matching run
// that did not finish (killed without its end-of-run summary, or stopped by a signal short of
// its end time: RunRecord::finished) is continued from DIR/checkpoint.h5, so a plan's hours of SPH
// can span several sittings. `label` names the run in messages. Throws CalibrationError on a
// mismatch (the reason and what to do) or failure.
RunRecord obtain_run(const std::string& label, const std::string& scene_file,
                     const std::string& directory, double dp, bool same_commit,
                     const RunLauncher& launcher, const std::string& code_version,
                     std::ostream& log, bool* reused = nullptr);

// One run to find or make (obtain_run's arguments that differ between runs).
struct RunRequest {
  std::string label, scene_file, directory;
};
struct RunOutcome {
  RunRecord record;
  bool reused = false;
};

// obtain_run for each request, in order, up to `jobs` missing runs made at the same time (each
// its own `wec run` process; the launcher must allow concurrent calls); the log gets one run's
// messages at a time. After a failure no further run is started (a plan error must not cost
// hours of SPH first); once the started runs have finished, the first failure in request order
// is rethrown.
std::vector<RunOutcome> obtain_runs_side_by_side(const std::vector<RunRequest>& requests, int jobs,
                                                 double dp, bool same_commit,
                                                 const RunLauncher& launcher,
                                                 const std::string& code_version,
                                                 std::ostream& log);

// Finds or makes a batch of runs with obtain_runs_side_by_side's contract (every request's
// outcome, in order, or a CalibrationError): the local processes of obtain_runs_side_by_side,
// or a Slurm job array (slurm_executor.hpp).
using BatchRunner = std::function<std::vector<RunOutcome>(
    const std::vector<RunRequest>& requests, double dp, bool same_commit,
    const std::string& code_version, std::ostream& log)>;

// The scene file a planned run is made from: its `scene`, or, when the plan or the run has scene
// edits (`set`), the derived file <runs>/scenes/<name>.toml (written when it changed).
std::string run_scene_file(const CalibrationPlan& plan, const PlannedRun& run);

// Every run of the plan, in plan order. `launcher` may be empty: then a missing run is an error.
// Up to plan.jobs missing runs are made at the same time (the launcher must allow concurrent
// calls: `wec run` child processes do). After a failure no further run is started. Throws
// CalibrationError naming the run and what to do (the first failing run in plan order, after
// every started run has finished).
std::vector<ObtainedRun> obtain_runs(const CalibrationPlan& plan, const RunLauncher& launcher,
                                     const std::string& code_version, std::ostream& log);

// The same through `batch` (the plan's jobs do not apply: `batch` has its own).
std::vector<ObtainedRun> obtain_runs_by(const CalibrationPlan& plan, const BatchRunner& batch,
                                        const std::string& code_version, std::ostream& log);

// The runs of the plan that exist, match and have finished, in plan order, without running
// anything (a preview of a plan whose SPH is still going); each other run goes to `missing` as
// one line saying why.
std::vector<ObtainedRun> finished_runs(const CalibrationPlan& plan, const std::string& code_version,
                                       std::ostream& log, std::vector<std::string>& missing);

}  // namespace wec::calibration
