// tools/run_costs.py against run.h5 files written by RunWriter: a finished run's row has its
// particles (first snapshot), steps, particle-steps and, with --rate, particle-steps / rate in
// hours; a run without its end-of-run summary (running or killed) is named as such.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <vector>

#include "sph/io/run_writer.hpp"
#include "tests/sph/io/temp_dir.hpp"
#include "tests/sph/wec_process.hpp"

namespace wec::sph::io {
namespace {

void write_run(const std::string& dir, std::size_t n, bool summary) {
  RunWriter w = RunWriter::create(dir, {"", "0.1.0 (test)", 3, 0.1, 0.13, 30, 1000}, {{"x", "m"}});
  const double x = 1.0;
  w.append(0.0, std::span<const double>(&x, 1));
  std::vector<double> pos(3 * n, 0.0), vel(3 * n, 0.0), rho(n, 1000.0), p(n, 0.0);
  std::vector<int> kind(n, 0);
  SnapshotView s;
  s.dim = 3;
  s.n = n;
  s.position = pos.data();
  s.velocity = vel.data();
  s.density = rho.data();
  s.pressure = p.data();
  s.kind = kind.data();
  w.write_snapshot(s);
  if (!summary) return;
  w.set_attribute("end_time", 2.0);
  w.set_attribute("target_end_time", 2.0);
  w.set_attribute("steps", 500.0);
  w.set_attribute("wall_seconds", 7200.0);
  w.set_attribute("threads", 2.0);
  w.set_attribute("particle_steps_per_second", 1.0e5);
}

TEST(RunCosts, TabulatesFinishedAndUnfinishedRuns) {
  testing::TempDir dir("run_costs");
  write_run(dir.file("a_done"), 720, true);
  write_run(dir.file("b_going"), 100, false);
  const std::string out = dir.file("out.txt");
  const std::string cmd = std::string("/usr/bin/python3 ") + WECSPH_SOURCE_DIR +
                          "/tools/run_costs.py " + dir.str() + " --rate 100 > " + out + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << scenetest::slurp(out);
  const std::string text = scenetest::slurp(out);
  // 720 x 500 = 3.6e5 particle-steps, 1.00 h at 100 particle-steps/s; 7200 s = 2.00 h of wall
  EXPECT_NE(text.find("| a_done | 720 | 2.00 | 500 | 3.6e+05 | 2.00 | 1.00 | 2 | 1e+05 | 0.1.0 "
                      "(test) |"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("| b_going | 100 | – (no summary: running, or killed) |"), std::string::npos)
      << text;
  EXPECT_NE(text.find("1 of 2 runs with a summary, 3.6e+05 particle-steps: 1.0 h"),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace wec::sph::io
