#include "sph/io/progress.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

namespace wec::sph::io {
namespace {

// Captures what a reporter prints, one entry per line.
struct Capture {
  std::FILE* file = std::tmpfile();
  ~Capture() { std::fclose(file); }
  std::vector<std::string> lines() const {
    std::rewind(file);
    std::vector<std::string> out;
    char buffer[512];
    while (std::fgets(buffer, sizeof buffer, file)) out.emplace_back(buffer);
    return out;
  }
};

TEST(Progress, LineShowsEveryField) {
  ProgressState s;
  s.time = 0.125;
  s.end_time = 1.0;
  s.step = 4321;
  s.dt = 2.5e-5;
  s.n_particles = 50000;
  s.particle_steps_per_second = 1.234e6;
  s.eta_seconds = 125;
  EXPECT_EQ(ProgressReporter::format(s),
            "t 0.1250 / 1.0000 s ( 12.5%)  step 4321  dt 2.500e-05 s  50000 particles  1.23e+06 "
            "particle-steps/s  ETA 2 min 05 s");
  s.particle_steps_per_second = 0;
  s.eta_seconds = -1;
  const std::string unknown = ProgressReporter::format(s);
  EXPECT_NE(unknown.find("? particle-steps/s"), std::string::npos);
  EXPECT_NE(unknown.find("ETA ?"), std::string::npos);
}

TEST(Progress, DurationsReadNaturally) {
  EXPECT_EQ(ProgressReporter::format_duration(42.4), "42 s");
  EXPECT_EQ(ProgressReporter::format_duration(185), "3 min 05 s");
  EXPECT_EQ(ProgressReporter::format_duration(7620), "2 h 07 min");
  EXPECT_EQ(ProgressReporter::format_duration(-1), "?");
}

// 1000 particles, 10 steps per wall second, 0.01 s simulated per step, end time 1 s.
void drive(ProgressReporter& p, double& now, int seconds) {
  for (int k = 0; k <= 10 * seconds; ++k) {
    now = 0.1 * k;
    p.update(0.01 * k, k, 0.01, 1000);
  }
}

TEST(Progress, RatesAndEtaFromTheClock) {
  Capture out;
  double now = 0;
  ProgressReporter p(1.0, false, out.file, false, [&now] { return now; });
  EXPECT_EQ(p.interval(), 5.0);
  drive(p, now, 6);  // a line at 5 s
  const std::vector<std::string> lines = out.lines();
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("t 0.5000 / 1.0000 s"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("1e+04 particle-steps/s"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("ETA 5 s"), std::string::npos) << lines[0];
  EXPECT_DOUBLE_EQ(p.wall_seconds(), 6.0);
  p.finish();  // the state at 6 s was not printed yet
  EXPECT_EQ(out.lines().size(), 2u);
  p.finish();  // nothing new
  EXPECT_EQ(out.lines().size(), 2u);
}

TEST(Progress, TerminalPrintsFourLinesPerSecond) {
  Capture out;
  double now = 0;
  ProgressReporter p(1.0, false, out.file, true, [&now] { return now; });
  drive(p, now, 3);
  // lines at 0.3, 0.6, ... : one per 0.25 s rounded up to the 0.1 s step spacing
  EXPECT_EQ(out.lines().size(), 10u);
}

TEST(Progress, QuietPrintsNothing) {
  Capture out;
  double now = 0;
  ProgressReporter p(1.0, true, out.file, true, [&now] { return now; });
  drive(p, now, 3);
  p.finish();
  EXPECT_TRUE(out.lines().empty());
}

}  // namespace
}  // namespace wec::sph::io
