// tools/plot_run.py against a run.h5 written by RunWriter (the contract's two ends meet here).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "sph/io/run_writer.hpp"
#include "tests/sph/io/temp_dir.hpp"

namespace wec::sph::io {
namespace {

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(PlotRun, PlotsChosenSeriesAndRejectsUnknownOnes) {
  testing::TempDir dir("plot");
  {
    RunWriter w = RunWriter::create(dir.str(), {"", "test", 2, 0.01, 0.013, 30, 1000},
                                    {{"front_x", "m"}, {"p_wall", "Pa"}, {"e_kin", "J"}});
    for (int k = 0; k < 50; ++k) {
      const double values[3] = {0.01 * k, 100.0 * k, 0.5 * k * k};
      w.append(0.01 * k, values);
    }
  }
  const std::string tool =
      std::string("/usr/bin/python3 ") + WECSPH_SOURCE_DIR + "/tools/plot_run.py ";
  const std::string run = dir.file("run.h5");
  const std::string png = dir.file("series.png");
  ASSERT_EQ(shell(tool + run + " front_x p_wall -o " + png + " > /dev/null"), 0);
  std::ifstream in(png, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_EQ(shell(tool + run + " no_such_series -o " + png + " 2> /dev/null"), 2);
  EXPECT_EQ(shell(tool + run + " --list | grep -c 'front_x *m *50 rows' > /dev/null"), 0);
}

}  // namespace
}  // namespace wec::sph::io
