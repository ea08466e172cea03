#pragma once
// One SPH run as the calibration reads it: the root attributes and the /series of DIR/run.h5
// (output contract, docs/OUTPUT.md). Snapshots are not read.
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace wec::calibration {

struct RunRecord {
  std::string file;  // path of run.h5
  std::string scene, version;
  int dim = 0;
  double dp = 0, h = 0, c0 = 0, rho0 = 0;
  // summary attributes, written when a run ends or is stopped by a signal (NaN when absent:
  // the run was killed); end_time is where it got to, target_end_time where it was going
  // (files older than that attribute: the scene's [time] end when the run had no --set)
  double wall_seconds = std::nan(""), threads = std::nan(""),
         particle_steps_per_second = std::nan(""), end_time = std::nan(""),
         target_end_time = std::nan("");
  // particles of the first snapshot (/snapshots/000000), 0 when the run wrote no snapshot: a
  // check that today's code builds the scene into the same particles
  std::size_t initial_particles = 0;
  std::vector<double> time;                           // /series/time, s
  std::map<std::string, std::vector<double>> series;  // every other /series dataset
  std::map<std::string, std::string> units;           // their `units` attributes

  // Whether the run reached its scene's end: a run stopped by SIGTERM writes its summary too,
  // so the summary alone does not say it finished. Without an end time to compare, the summary
  // decides.
  bool finished() const;
  // A channel by name; throws CalibrationError listing the channels the run has.
  const std::vector<double>& channel(const std::string& name) const;
  // The sum of several channels (e.g. fluid + gravity moment).
  std::vector<double> sum(const std::vector<std::string>& names) const;
};

// Reads DIR/run.h5 (or the file itself when `path` ends in .h5). Throws CalibrationError when
// the file is absent, unreadable or breaks the contract (series of different lengths).
RunRecord read_run_record(const std::string& path);

}  // namespace wec::calibration
