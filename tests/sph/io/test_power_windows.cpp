// tools/power_windows.py against a run.h5 written by RunWriter: the mean PTO power over a window
// is the PTO work over it divided by its length, so a power that settles as 60 (1 - e^(-t/3)) W
// gives that law's means, and the steady window reads 0% against itself.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>

#include "sph/io/run_writer.hpp"
#include "tests/sph/io/temp_dir.hpp"
#include "tests/sph/wec_process.hpp"

namespace wec::sph::io {
namespace {

TEST(PowerWindows, MeansOfAKnownSettlingPower) {
  testing::TempDir dir("power_windows");
  // E(t) = integral of 60 (1 - e^(-s/3)) ds = 60 (t - 3 (1 - e^(-t/3)))
  auto energy = [](double t) { return 60.0 * (t - 3.0 * (1.0 - std::exp(-t / 3.0))); };
  {
    RunWriter w = RunWriter::create(dir.str(), {"", "test", 3, 0.1, 0.13, 30, 1000},
                                    {{"float.pto_energy", "J"}});
    for (int k = 0; k <= 3000; ++k) {
      const double t = 0.01 * k, e = energy(t);
      w.append(t, std::span<const double>(&e, 1));
    }
  }
  const std::string out = dir.file("out.txt");
  const std::string cmd = std::string("/usr/bin/python3 ") + WECSPH_SOURCE_DIR +
                          "/tools/power_windows.py " + dir.str() +
                          " --T 2.5 --window 5:10 --window 20:30 > " + out + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << scenetest::slurp(out);
  const std::string text = scenetest::slurp(out);
  auto mean = [&](double a, double b) { return (energy(b) - energy(a)) / (b - a); };
  char line[160];
  std::snprintf(line, sizeof line, "[  5.00,  10.00] s  %10.4f W  %+6.2f%% of the last",
                mean(5, 10), 100 * (mean(5, 10) / mean(20, 30) - 1));
  EXPECT_NE(text.find(line), std::string::npos) << line << "\nin:\n" << text;
  std::snprintf(line, sizeof line, "[ 20.00,  30.00] s  %10.4f W   +0.00%% of the last",
                mean(20, 30));
  EXPECT_NE(text.find(line), std::string::npos) << line << "\nin:\n" << text;
  // period by period from T: the first period [2.5, 5.0]
  std::snprintf(line, sizeof line, "[  2.50,   5.00] s  %10.4f W", mean(2.5, 5.0));
  EXPECT_NE(text.find(line), std::string::npos) << line << "\nin:\n" << text;
  // a window outside the record is refused
  const std::string bad = std::string("/usr/bin/python3 ") + WECSPH_SOURCE_DIR +
                          "/tools/power_windows.py " + dir.str() + " --T 2.5 --window 25:40 > " +
                          out + " 2>&1";
  EXPECT_NE(std::system(bad.c_str()), 0);
  EXPECT_NE(scenetest::slurp(out).find("outside the record"), std::string::npos);
}

}  // namespace
}  // namespace wec::sph::io
