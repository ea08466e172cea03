#include "calibration/slurm_executor.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <regex>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "calibration/calibration_error.hpp"

namespace wec::calibration {

namespace fs = std::filesystem;

namespace {

const char* const kMarker = "slurm_task";  // DIR/slurm_task: JOBID_TASKID of the task making DIR

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Captured {
  int status = -1;
  std::string output;  // stdout and stderr
};

Captured capture(const std::string& command) {
  Captured c;
  std::fflush(nullptr);
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return c;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) c.output.append(buf, n);
  const int rc = pclose(p);
  c.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return c;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

std::string read_marker(const std::string& dir) {
  std::ifstream in(fs::path(dir) / kMarker);
  std::string id;
  in >> id;
  return id;
}

void write_marker(const std::string& dir, const std::string& id) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  std::ofstream(fs::path(dir) / kMarker) << id << "\n";
}

// JOBID_TASKID -> state (PENDING, RUNNING, COMPLETING, ...) of this user's array tasks in the
// queue, one line per task (squeue -r).
std::map<std::string, std::string> queued_tasks() {
  // %i: JOBID_TASKID for an array task, pending or running (%A_%a names a running task by its own
  // job id, and a pending one's task as "(null)")
  Captured c;
  for (int attempt = 0; attempt < 3; ++attempt) {  // a busy controller may time out once
    if (attempt) std::this_thread::sleep_for(std::chrono::seconds(5));
    c = capture("squeue --me --noheader --array --format='%i %T'");
    if (c.status == 0) break;
  }
  if (c.status != 0)
    throw CalibrationError(
        fmt::format("squeue failed (status {}): {}", c.status, trimmed(c.output)));
  std::map<std::string, std::string> out;
  std::istringstream in(c.output);
  for (std::string id, state; in >> id >> state;) out[id] = state;
  return out;
}

// How Slurm's accounting saw a task end (TIMEOUT, CANCELLED by 0, FAILED...); empty where sacct
// does not answer (a cluster without accounting storage).
std::string accounted_state(const std::string& id) {
  const Captured c =
      capture("sacct --noheader --allocations --parsable2 --format=State --jobs=" + quote(id));
  if (c.status != 0) return "";
  const std::string s = trimmed(c.output);
  return s.substr(0, s.find('\n'));
}

bool running_state(const std::string& s) {
  return s == "RUNNING" || s == "COMPLETING" || s == "CONFIGURING" || s == "STAGE_OUT";
}

std::string timestamp() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", std::gmtime(&t));
  return fmt::format("{}-{}", buf, getpid());
}

bool has_cpus_per_task(const std::string& args) {
  static const std::regex option(R"((^|\s)(-c|--cpus-per-task)(\s|=|[0-9]))");
  return std::regex_search(args, option);
}

}  // namespace

std::string missing_slurm_command() {
  const char* path = std::getenv("PATH");
  for (const char* tool : {"sbatch", "squeue", "scancel"}) {
    bool found = false;
    std::istringstream dirs(path ? path : "");
    for (std::string d; !found && std::getline(dirs, d, ':');)
      found = !d.empty() && access((fs::path(d) / tool).c_str(), X_OK) == 0;
    if (!found) return tool;
  }
  return "";
}

std::string job_array_script(const std::vector<RunRequest>& tasks, const SlurmOptions& options,
                             const std::string& slurm_dir) {
  std::string s =
      "#!/bin/bash\n"
      "# Written by wec (calibration/slurm_executor.cpp): one `wec run` per array task, the same\n"
      "# command as a local run; a run folder holding a checkpoint is continued (--resume).\n"
      "# Slurm's own output: " +
      slurm_dir + "/%A_%a.out; each run's log: its folder's run.log.\n";
  s += "scenes=(\n";
  for (const auto& t : tasks) s += "  " + quote(fs::absolute(t.scene_file).string()) + "\n";
  s += ")\ndirs=(\n";
  for (const auto& t : tasks) s += "  " + quote(fs::absolute(t.directory).string()) + "\n";
  s += fmt::format(
      ")\n"
      "scene=${{scenes[$SLURM_ARRAY_TASK_ID]}}\n"
      "dir=${{dirs[$SLURM_ARRAY_TASK_ID]}}\n"
      "threads=${{SLURM_CPUS_PER_TASK:-{}}}\n"
      "mkdir -p \"$dir\"\n"
      "echo \"== Slurm task ${{SLURM_ARRAY_JOB_ID}}_${{SLURM_ARRAY_TASK_ID}} on $(hostname), "
      "$threads thread(s)\" >>\"$dir/run.log\"\n"
      "if [ -f \"$dir/run.h5\" ] && [ -f \"$dir/checkpoint.h5\" ]; then\n"
      "  exec {} run \"$scene\" --resume \"$dir\" --threads \"$threads\" >>\"$dir/run.log\" "
      "2>&1\n"
      "fi\n"
      "exec {} run \"$scene\" --out \"$dir\" --threads \"$threads\" >>\"$dir/run.log\" 2>&1\n",
      options.cpus_per_task, quote(options.wec), quote(options.wec));
  return s;
}

std::vector<RunOutcome> obtain_runs_slurm(const std::vector<RunRequest>& requests, double dp,
                                          bool same_commit, const SlurmOptions& options,
                                          const std::string& code_version, std::ostream& log,
                                          std::string* description) {
  std::vector<RunOutcome> out(requests.size());
  if (requests.empty()) return out;
  const std::size_t n = requests.size();

  // ---- what each run needs: nothing, its task still in the queue, or a new task ----
  std::vector<std::string> task(n);  // the task making the run (submitted earlier or now)
  std::vector<bool> ours(n, false);  // made by a task of this executor
  bool any_marker = false;
  for (std::size_t i = 0; i < n; ++i) {
    task[i] = read_marker(requests[i].directory);
    ours[i] = !task[i].empty();
    any_marker = any_marker || ours[i];
  }
  // the queue only matters for tasks of an earlier submission (a first submission checks every
  // run before it asks Slurm anything)
  std::map<std::string, std::string> queue;
  if (any_marker) queue = queued_tasks();
  std::vector<std::size_t> to_submit;
  for (std::size_t i = 0; i < n; ++i) {
    const RunRequest& r = requests[i];
    if (queue.count(task[i])) continue;  // submitted earlier, still queued or running: wait
    RunRecord rec;
    std::string why;
    switch (run_state(r.scene_file, r.directory, dp, same_commit, code_version, rec, why)) {
      case RunState::mismatched:
        throw CalibrationError(cannot_reuse(r.label, r.directory, why));
      case RunState::finished:
        break;
      case RunState::unfinished:
        if (!ours[i])  // not ours to start over
          throw CalibrationError(fmt::format(
              "run {}: {}/run.h5 is unfinished (stopped at t = {:.4g} s) and there is no "
              "checkpoint to continue it from; remove that folder to rerun it",
              r.label, r.directory, rec.time.empty() ? 0.0 : rec.time.back()));
        [[fallthrough]];  // our task died before its first checkpoint: the task starts over
      case RunState::resumable:
      case RunState::absent:
        to_submit.push_back(i);
        break;
    }
  }

  const auto stop_signal = [&] { return options.stop_signal ? options.stop_signal() : 0; };
  // ---- one job array of the runs to make ----
  // (not after a stop: e.g. a signal while `wec study` fitted an earlier batch)
  if (const int sig = stop_signal(); sig && !to_submit.empty())
    throw RunsQueued(fmt::format("stopped (signal {}) before submitting {} run(s); run the same "
                                 "command again to submit them",
                                 sig, to_submit.size()),
                     sig);
  const std::string slurm_dir =
      (fs::path(requests.front().directory).parent_path() / "slurm").string();
  std::vector<std::string> arrays;
  if (!to_submit.empty()) {
    std::vector<RunRequest> tasks;
    for (std::size_t i : to_submit) tasks.push_back(requests[i]);
    fs::create_directories(slurm_dir);
    const std::string script =
        (fs::path(slurm_dir) / fmt::format("{}_{}.sh", options.job_name, timestamp())).string();
    std::ofstream(script) << job_array_script(tasks, options, slurm_dir);
    std::string cmd =
        fmt::format("sbatch --parsable --job-name={} --array=0-{} --output={}",
                    quote(options.job_name), tasks.size() - 1, quote(slurm_dir + "/%A_%a.out"));
    if (!has_cpus_per_task(options.sbatch_args))
      cmd += fmt::format(" --cpus-per-task={}", options.cpus_per_task);
    if (!options.sbatch_args.empty()) cmd += " " + options.sbatch_args;
    cmd += " " + quote(script);
    const Captured c = capture(cmd);
    const std::string answer = trimmed(c.output);
    const std::string job = answer.substr(0, answer.find(';'));  // "JOBID" or "JOBID;cluster"
    if (c.status != 0 || job.empty() || job.find_first_not_of("0123456789") != std::string::npos)
      throw CalibrationError(
          fmt::format("sbatch failed (status {}): {}\n  command: {}", c.status, answer, cmd));
    arrays.push_back(job);
    for (std::size_t k = 0; k < to_submit.size(); ++k) {
      const std::size_t i = to_submit[k];
      task[i] = fmt::format("{}_{}", job, k);
      ours[i] = true;
      write_marker(requests[i].directory, task[i]);
    }
    log << fmt::format("  slurm: submitted job array {} of {} run(s): {}\n", job, tasks.size(),
                       script);
    for (std::size_t i : to_submit)
      log << fmt::format("  {:<24} task {}  {}\n", requests[i].label, task[i],
                         requests[i].directory);
    log << std::flush;
  }

  // ---- wait: one progress line per change ----
  std::vector<std::size_t> tracked;
  for (std::size_t i = 0; i < n; ++i)
    if (!task[i].empty()) tracked.push_back(i);
  for (std::size_t i : tracked)
    if (const auto job = task[i].substr(0, task[i].find('_'));
        std::find(arrays.begin(), arrays.end(), job) == arrays.end())
      arrays.push_back(job);
  std::map<std::size_t, bool> ended_finished;  // tracked runs whose task left the queue
  std::string last_line;
  while (!tracked.empty()) {
    queue = queued_tasks();
    int done = 0, running = 0, pending = 0, failed = 0;
    for (std::size_t i : tracked) {
      if (const auto q = queue.find(task[i]); q != queue.end()) {
        (running_state(q->second) ? running : pending)++;
        continue;
      }
      if (!ended_finished.count(i)) {
        RunRecord rec;
        std::string why;
        ended_finished[i] = run_state(requests[i].scene_file, requests[i].directory, dp,
                                      same_commit, code_version, rec, why) == RunState::finished;
      }
      (ended_finished[i] ? done : failed)++;
    }
    const std::string line =
        fmt::format("  slurm: {} done, {} running, {} pending, {} failed of {}", done, running,
                    pending, failed, tracked.size());
    if (line != last_line) log << line << "\n" << std::flush;
    last_line = line;
    if (running + pending == 0) break;
    const auto left_in_slurm = [&](int sig) {
      return RunsQueued(
          fmt::format(
              "{}{} of {} run(s) queued or running in Slurm job array(s) {}{} (squeue "
              "--me); run the same command again to collect them and resubmit any that "
              "fail{}",
              sig ? fmt::format("stopped waiting (signal {}): ", sig) : "", running + pending,
              tracked.size(), fmt::join(arrays, ", "), sig ? ", which go on" : "",
              sig ? fmt::format(", or `scancel {}` to stop them", fmt::join(arrays, " ")) : ""),
          sig);
    };
    if (!options.wait) throw left_in_slurm(0);
    // the poll interval in short slices, so that a stop signal is answered at once
    const auto until =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(options.poll_seconds);
    do {
      if (const int sig = stop_signal()) throw left_in_slurm(sig);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    } while (std::chrono::steady_clock::now() < until);
  }

  // ---- collect: every run read as a reused one; a task that did not finish it is named ----
  std::vector<std::string> errors;
  for (std::size_t i = 0; i < n; ++i) {
    const RunRequest& r = requests[i];
    RunRecord rec;
    std::string why;
    const RunState state =
        run_state(r.scene_file, r.directory, dp, same_commit, code_version, rec, why);
    const std::string h5 = (fs::path(r.directory) / "run.h5").string();
    if (state == RunState::finished) {
      out[i] = {std::move(rec), !ours[i]};
      log << fmt::format("  {:<24} {}  {}\n", r.label,
                         ours[i] ? "made by Slurm task " + read_marker(r.directory) : "reused", h5);
      std::error_code ec;
      fs::remove(fs::path(r.directory) / kMarker, ec);  // collected: a later use reuses it
      continue;
    }
    if (state == RunState::mismatched) {
      errors.push_back(fmt::format("run {}: the run made does not match: {}", r.label, why));
      continue;
    }
    const std::string ended = accounted_state(task[i]);
    const std::string run_log = (fs::path(r.directory) / "run.log").string();
    errors.push_back(fmt::format(
        "run {}: Slurm task {} ended{} without finishing it ({}); the end of {}:{}\n  rerun the "
        "command to resubmit it{}",
        r.label, task[i], ended.empty() ? "" : " " + ended,
        state == RunState::absent
            ? "no run.h5"
            : fmt::format("stopped at t = {:.4g} s", rec.time.empty() ? 0.0 : rec.time.back()),
        run_log, last_lines(run_log, 5),
        state == RunState::resumable ? " (it continues from its checkpoint)" : ""));
  }
  if (description)
    *description =
        arrays.empty()
            ? "slurm: every run was there, none submitted"
            : fmt::format("slurm: job array(s) {}, one `wec run --threads {}` per task{}",
                          fmt::join(arrays, ", "),
                          has_cpus_per_task(options.sbatch_args)
                              ? std::string("$SLURM_CPUS_PER_TASK")
                              : std::to_string(options.cpus_per_task),
                          options.sbatch_args.empty() ? "" : ", sbatch " + options.sbatch_args);
  if (!errors.empty()) {
    for (std::size_t k = 1; k < errors.size(); ++k) log << "  " << errors[k] << "\n";
    throw CalibrationError(errors.size() == 1
                               ? errors.front()
                               : fmt::format("{} (and {} more run(s) unfinished, listed above)",
                                             errors.front(), errors.size() - 1));
  }
  return out;
}

}  // namespace wec::calibration
