#include "sph/io/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>

namespace wec::sph::io {

namespace {
constexpr double kTerminalInterval = 0.25;  // s between lines on a terminal
constexpr double kLogInterval = 5.0;        // s between lines in a log file or pipe

double steady_seconds() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}
}  // namespace

ProgressReporter::ProgressReporter(double end_time, bool quiet)
    : ProgressReporter(end_time, quiet, stdout, isatty(fileno(stdout)) != 0, steady_seconds) {}

ProgressReporter::ProgressReporter(double end_time, bool quiet, std::FILE* out, bool terminal,
                                   std::function<double()> clock)
    : end_time_(end_time),
      quiet_(quiet),
      out_(out),
      interval_(terminal ? kTerminalInterval : kLogInterval),
      clock_(std::move(clock)),
      start_wall_(clock_()) {
  state_.end_time = end_time;
}

void ProgressReporter::update(double t, long long step, double dt, std::size_t n_particles) {
  const double now = clock_();
  if (!started_) {
    // the first call starts the rate clocks (a resumed run does not start at step 0)
    started_ = true;
    first_wall_ = last_print_ = now;
    first_time_ = last_print_time_ = t;
    first_step_ = last_print_step_ = step;
  } else {
    particle_steps_since_print_ +=
        static_cast<double>(step - state_.step) * static_cast<double>(n_particles);
  }
  state_.time = t;
  state_.step = step;
  state_.dt = dt;
  state_.n_particles = n_particles;
  pending_ = true;
  if (now - last_print_ >= interval_) print(now);
}

void ProgressReporter::finish() {
  if (pending_ && started_ && state_.step != last_print_step_) print(clock_());
}

void ProgressReporter::print(double now) {
  const double since = now - last_print_;
  if (since > 0) state_.particle_steps_per_second = particle_steps_since_print_ / since;
  // ETA from the mean simulated-time rate since the first update
  const double elapsed = now - first_wall_;
  const double advanced = state_.time - first_time_;
  state_.eta_seconds = (elapsed > 0 && advanced > 0)
                           ? std::max(0.0, end_time_ - state_.time) * elapsed / advanced
                           : -1;
  particle_steps_total_ += particle_steps_since_print_;
  particle_steps_since_print_ = 0;
  last_print_ = now;
  last_print_step_ = state_.step;
  last_print_time_ = state_.time;
  pending_ = false;
  if (quiet_ || out_ == nullptr) return;
  std::fputs((format(state_) + "\n").c_str(), out_);
  std::fflush(out_);
}

double ProgressReporter::wall_seconds() const {
  return clock_() - start_wall_;
}

std::string ProgressReporter::format_duration(double seconds) {
  if (!(seconds >= 0) || !std::isfinite(seconds)) return "?";
  const long long s = std::llround(seconds);
  if (s < 60) return fmt::format("{} s", s);
  if (s < 3600) return fmt::format("{} min {:02d} s", s / 60, s % 60);
  return fmt::format("{} h {:02d} min", s / 3600, (s % 3600) / 60);
}

std::string ProgressReporter::format(const ProgressState& p) {
  const double percent = p.end_time > 0 ? 100.0 * p.time / p.end_time : 0.0;
  std::string rate =
      p.particle_steps_per_second > 0 ? fmt::format("{:.3g}", p.particle_steps_per_second) : "?";
  return fmt::format(
      "t {:.4f} / {:.4f} s ({:5.1f}%)  step {}  dt {:.3e} s  {} particles  {} "
      "particle-steps/s  ETA {}",
      p.time, p.end_time, percent, p.step, p.dt, p.n_particles, rate,
      p.eta_seconds < 0 ? std::string("?") : format_duration(p.eta_seconds));
}

}  // namespace wec::sph::io
