#pragma once
// One progress line for long runs: simulated time / end time, step, Δt, particle count,
// particle-steps per second and ETA. On a terminal a line every 0.25 s, otherwise (log file,
// pipe) every 5 s; nothing in quiet mode.
#include <cstddef>
#include <cstdio>
#include <functional>
#include <string>

namespace wec::sph::io {

// What one line shows; `format` is separate from the timing so it can be tested.
struct ProgressState {
  double time = 0, end_time = 0, dt = 0;
  long long step = 0;
  std::size_t n_particles = 0;
  double particle_steps_per_second = 0;  // 0: not known yet
  double eta_seconds = -1;               // < 0: not known yet
};

class ProgressReporter {
 public:
  // Prints to stdout; terminal or not decided by isatty(stdout).
  ProgressReporter(double end_time, bool quiet);
  // For tests and other sinks: explicit stream, interval choice and clock (seconds, monotonic).
  ProgressReporter(double end_time, bool quiet, std::FILE* out, bool terminal,
                   std::function<double()> clock);

  // Call every step; prints when a line is due (the first call only starts the clocks).
  void update(double t, long long step, double dt, std::size_t n_particles);
  // Prints the last state once more, if anything changed since the last line.
  void finish();
  double wall_seconds() const;  // since construction
  double interval() const { return interval_; }

  static std::string format(const ProgressState& state);
  static std::string format_duration(double seconds);  // "42 s", "3 min 05 s", "2 h 07 min"

 private:
  void print(double now);

  double end_time_;
  bool quiet_;
  std::FILE* out_;
  double interval_;
  std::function<double()> clock_;
  double start_wall_;
  bool started_ = false;
  double first_wall_ = 0, first_time_ = 0;
  long long first_step_ = 0;
  double last_print_ = 0;
  long long last_print_step_ = 0;
  double last_print_time_ = 0;
  double particle_steps_since_print_ = 0;
  double particle_steps_total_ = 0;
  ProgressState state_;
  bool pending_ = false;
};

}  // namespace wec::sph::io
