// `wec study accuracy --skip-sph`: the ROM fidelity part against a spot-check result. The SPH
// power at C_opt is set to the linear ROM's own power there, so the linear level must show a 0%
// error and the others their (nonzero) difference from it; every level is timed.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <regex>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include <gtest/gtest.h>

#include "rom/device_file.hpp"
#include "rom/linear_theory.hpp"
#include "tests/calibration/cli_helpers.hpp"
#include "tests/calibration/synthetic_plan.hpp"
#include "tests/sph/io/temp_dir.hpp"

using wec::calibration::clitest::read;
using wec::calibration::clitest::run_wec;
using wec::sph::io::testing::TempDir;

namespace {

// `wec study accuracy` on the coarse 2D free decay (cases/wavestar_decay_2d.toml at dp 0.25, 0.2
// and 0.14 m, 3.5 s, no wave runs) with the options `extra`, writing OUT and the markdown DOC.
std::string decay_study(const std::string& extra, const std::string& out, const std::string& doc) {
  return "study accuracy --device " WECSPH_SOURCE_DIR
         "/cases/wavestar_2d.linear-theory.toml --decay-scene " WECSPH_SOURCE_DIR
         "/cases/wavestar_decay_2d.toml --dp 0.25,0.2,0.14 --decay-end 3.5 --no-wave " +
         extra + " --out " + out + " --doc " + doc;
}

}  // namespace

TEST(WecStudyAccuracy, RomFidelityLevelsAgainstASpotcheck) {
  TempDir dir("cmd_study");
  const std::string dev = WECSPH_SOURCE_DIR "/cases/wavestar_2d.linear-theory.toml";
  ASSERT_EQ(run_wec("optimise " + dev + " --H 0.1 --T 2.0 --fidelity linear -q", dir.file("o.txt")),
            0);
  std::smatch m;
  const std::string opt = read(dir.file("o.txt"));
  ASSERT_TRUE(std::regex_search(opt, m, std::regex("C_opt ([0-9.e+]+) .* P_opt ([0-9.e+]+) W")))
      << opt;
  const double C = std::stod(m[1]), P = std::stod(m[2]);
  std::ofstream(dir.file("spotcheck.toml"))
      << "device = \"" << dev << "\"\nH = 0.1\nT = 2.0\nC_opt = " << C
      << "\n[[points]]\nfactor = 1\nC = " << C << "\nP_rom = " << P << "\nP_sph = " << P
      << "\ndp = 0.1\n[[points]]\nfactor = 2\nC = " << 2 * C << "\nP_rom = 1\nP_sph = " << P
      << "\ndp = 0.1\n";
  const std::string out = dir.file("acc");
  ASSERT_EQ(run_wec("study accuracy --skip-sph --device " + dev + " --spotcheck " +
                        dir.file("spotcheck.toml") + " --out " + out + " --doc " +
                        dir.file("ACCURACY.md"),
                    dir.file("log.txt")),
            0)
      << read(dir.file("log.txt"));
  const std::string md = read(dir.file("ACCURACY.md"));
  EXPECT_NE(md.find("| linear | 1 |"), std::string::npos) << md;
  // linear at C_opt: its own power, to the digits `wec optimise` printed (either sign of 0.0%)
  EXPECT_TRUE(md.find("| +0.0% |") != std::string::npos ||
              md.find("| -0.0% |") != std::string::npos)
      << md;
  for (const char* level :
       {"| nonlinear-hydrostatics |", "radiation-memory |", "nonlinear-froude-krylov |"})
    EXPECT_NE(md.find(level), std::string::npos) << level << "\n" << md;
  EXPECT_NE(md.find("wec study accuracy --device"), std::string::npos) << md;  // the command
  const std::string csv = read(out + "/fidelity.csv");
  int lines = 0;
  for (char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, 1 + 4 * 2) << csv;
  // a file that is not a spot-check result: exit 2
  std::ofstream(dir.file("bad.toml")) << "x = 1\n";
  EXPECT_EQ(
      run_wec("study accuracy --skip-sph --spotcheck " + dir.file("bad.toml") + " --out " + out,
              dir.file("log.txt")),
      2);
}

// The SPH part without the wave tank (`--no-wave`): a coarse 2D free decay at three dp. Each
// row has its period, damping ratio and cost; the Richardson limit is printed where the finest
// three converge monotonically, and the errors against it are each row's distance from it.
TEST(WecStudyAccuracy, DecayStudyReportsPeriodDampingAndTheirLimits) {
  TempDir dir("cmd_study_decay");
  const std::string out = dir.file("acc");
  const std::string cmd = decay_study("--reference-period 1.9", out, dir.file("ACCURACY_2D.md"));
  ASSERT_EQ(run_wec(cmd, dir.file("log.txt")), 0) << read(dir.file("log.txt"));
  const std::string md = read(dir.file("ACCURACY_2D.md"));
  EXPECT_NE(md.find("### Free-decay natural period"), std::string::npos) << md;
  EXPECT_EQ(md.find("### Wave height"), std::string::npos) << md;
  EXPECT_NE(md.find("| damping ratio"), std::string::npos) << md;
  EXPECT_NE(md.find("--reference-period 1.9 --no-wave"), std::string::npos) << md;
  EXPECT_NE(md.find("(accuracy_2d.png)"), std::string::npos) << md;  // named after the doc
  std::ifstream csv(out + "/resolution.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(
      line.rfind("quantity,dp,value,error_vs_finest,error_vs_theory,error_vs_extrapolated", 0), 0u)
      << line;
  int periods = 0, zetas = 0;
  while (std::getline(csv, line)) {
    periods += line.rfind("damped period,", 0) == 0;
    zetas += line.rfind("damping ratio,", 0) == 0;
  }
  EXPECT_EQ(periods, 3);
  EXPECT_EQ(zetas, 3);
  // either a limit with its order or the statement that there is none, for both quantities
  std::size_t said = 0;
  for (std::size_t at = 0; (at = md.find("Observed order of convergence", at)) != std::string::npos;
       ++at)
    ++said;
  EXPECT_EQ(said, 2u) << md;
  // the same command again reuses the three runs
  ASSERT_EQ(run_wec(cmd + " --no-run", dir.file("log2.txt")), 0) << read(dir.file("log2.txt"));
}

// With `--forced-scene`: the forced pitch at one period and three dp gives the apparent added
// inertia, B_eq and the linear optimum damping C_opt = |Z| / r² per dp. |Z| is at least its
// real part, so C_opt r² >= B_eq in every row; the 2D float's C_opt is within a factor 2 of the
// linear-theory file's (a wrong lever or a sign error in the reactance is not).
TEST(WecStudyAccuracy, ForcedStudyReportsTheOptimumDampingPerDp) {
  TempDir dir("cmd_study_forced");
  const std::string out = dir.file("acc");
  const std::string cmd = decay_study("--forced-scene " WECSPH_SOURCE_DIR
                                      "/cases/wavestar_forced_2d.toml --forced-T 2.0 "
                                      "--forced-amplitude 0.1 --forced-dp 0.25,0.2,0.14 "
                                      "--reference-c-opt 2e4",
                                      out, dir.file("ACCURACY_2D.md"));
  ASSERT_EQ(run_wec(cmd, dir.file("log.txt")), 0) << read(dir.file("log.txt"));
  const std::string md = read(dir.file("ACCURACY_2D.md"));
  EXPECT_NE(md.find("### Forced pitch in still water"), std::string::npos) << md;
  EXPECT_NE(md.find("--forced-scene"), std::string::npos) << md;  // reproducible
  EXPECT_NE(md.find("--reference-c-opt 20000"), std::string::npos) << md;
  std::ifstream csv(out + "/resolution.csv");
  std::string line;
  std::map<std::string, std::map<double, double>> value, vs_theory;
  while (std::getline(csv, line)) {
    std::stringstream ss(line);
    std::vector<std::string> f;
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (f.size() < 5 || f[0] == "quantity") continue;
    value[f[0]][std::stod(f[1])] = std::stod(f[2]);
    vs_theory[f[0]][std::stod(f[1])] = std::stod(f[4]);
  }
  ASSERT_EQ(value["C_opt"].size(), 3u) << read(dir.file("log.txt"));
  ASSERT_EQ(value["damping B_eq"].size(), 3u);
  ASSERT_EQ(value["apparent added inertia"].size(), 3u);
  const wec::rom::Device dev =
      wec::rom::read_device_file(WECSPH_SOURCE_DIR "/cases/wavestar_2d.linear-theory.toml");
  const double r = wec::rom::linearise(dev, 2 * std::numbers::pi / 2.0).lever;
  for (const auto& [dp, c] : value["C_opt"]) {
    EXPECT_GE(c * r * r, value["damping B_eq"][dp] * (1 - 1e-12)) << "dp " << dp;
    EXPECT_LT(std::abs(vs_theory["C_opt"][dp]), 1.0) << "dp " << dp << ": C_opt " << c;
  }
}

// With `--plan`: a whole calibration plan made at each dp and its ROM's answer. Synthetic runs
// stand in for SPH (tests/calibration/synthetic_plan.hpp) with a damping (1 + dp) times the
// truth's, so B must come back as that at each dp and extrapolate to the truth at dp -> 0; each
// dp's C_opt is what `wec optimise` finds on the device file that dp wrote.
TEST(WecStudyAccuracy, PlanStudyCalibratesAtEachDpAndOptimises) {
  namespace fs = std::filesystem;
  TempDir dir("cmd_study_plan");
  const std::vector<double> dps{0.04, 0.03, 0.02};
  for (double dp : dps) {
    auto truth = wec::calibration::synthetic::truth_of_device(
        WECSPH_SOURCE_DIR "/cases/wavestar_2d.linear-theory.toml");
    truth.dp = dp;
    truth.damping_scale = 1 + dp;
    truth.sph_edits = {fmt::format("domain.dp={:g}", dp)};
    const std::string at = dir.file(fmt::format("dp{:g}", dp));
    wec::calibration::synthetic::write_synthetic_calibration(at, truth);
    fs::create_directories(dir.file("runs"));
    fs::create_symlink(at + "/runs", dir.file(fmt::format("runs/plan_dp{:g}", dp)));
  }
  const std::string out = dir.file("acc");
  const std::string cmd = "study accuracy --device " + dir.file("dp0.02/device.toml") +
                          " --dp 0.04,0.03,0.02 --no-decay --no-wave --plan " +
                          dir.file("dp0.02/plan.toml") + " --plan-H 0.1 --plan-T 2.8 --runs " +
                          dir.file("runs") + " --out " + out + " --no-run";
  ASSERT_EQ(run_wec(cmd, dir.file("log.txt")), 0) << read(dir.file("log.txt"));
  const std::string md = read(out + "/ACCURACY.md");
  EXPECT_NE(md.find("### The calibration plan at each dp"), std::string::npos) << md;
  EXPECT_EQ(md.find("### Free-decay natural period"), std::string::npos) << md;
  EXPECT_NE(md.find("--no-decay"), std::string::npos) << md;
  std::ifstream csv(out + "/resolution.csv");
  std::map<std::string, std::map<double, std::vector<double>>> rows;  // value, vs limit
  for (std::string line; std::getline(csv, line);) {
    std::stringstream ss(line);
    std::vector<std::string> f;
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (f.size() < 6 || f[0] == "quantity") continue;
    rows[f[0]][std::stod(f[1])] = {std::stod(f[2]), std::stod(f[5])};
  }
  const double w = 2 * std::numbers::pi / 2.8, truth_b = 100.0 + 30.0 * w;
  ASSERT_EQ(rows["plan: radiation damping B"].size(), 3u) << read(dir.file("log.txt"));
  for (double dp : dps) {
    const auto& b = rows["plan: radiation damping B"][dp];
    EXPECT_NEAR(b[0], truth_b * (1 + dp), 0.01 * truth_b) << "dp " << dp;
    // B linear in dp: the limit dp -> 0 is the truth, so each row is dp / (1) above it
    EXPECT_NEAR(b[1], dp, 0.01) << "dp " << dp;
    const double c = rows["plan: ROM C_opt"][dp][0];
    ASSERT_EQ(run_wec(fmt::format("optimise {}/device_dp{:g}.toml --H 0.1 --T 2.8 -q", out, dp),
                      dir.file("opt.txt")),
              0)
        << read(dir.file("opt.txt"));
    std::smatch m;
    const std::string opt = read(dir.file("opt.txt"));
    ASSERT_TRUE(std::regex_search(opt, m, std::regex("C_opt ([0-9.e+]+)"))) << opt;
    EXPECT_NEAR(c, std::stod(m[1]), 0.01 * c) << "dp " << dp;
    EXPECT_GT(rows["plan: ROM P_opt"][dp][0], 0.0);
  }
}

// A spacing given twice is refused before any work (exit 2, one line naming the option): the
// observed order of a study with two equal spacings divides by zero.
TEST(WecStudyAccuracy, RepeatedSpacingsAreRefused) {
  TempDir dir("cmd_study_repeated");
  const std::string base = "study accuracy --device " WECSPH_SOURCE_DIR
                           "/cases/wavestar_2d.linear-theory.toml --no-run --out " +
                           dir.file("out");
  for (const auto& [args, option] : std::vector<std::pair<std::string, std::string>>{
           {" --dp 0.2,0.2,0.1", "--dp"},
           {" --dp 0.3,0.2,0.1 --no-decay --no-wave --plan " WECSPH_SOURCE_DIR
            "/cases/wavestar_2d_coarse.plan.toml --plan-dp 0.1,0.1,0.1",
            "--plan-dp"}}) {
    SCOPED_TRACE(args);
    const std::string log = dir.file("log.txt");
    EXPECT_EQ(run_wec(base + args, log), 2) << read(log);
    EXPECT_NE(read(log).find(option + ": a spacing is given twice"), std::string::npos)
        << read(log);
    EXPECT_FALSE(std::filesystem::exists(dir.file("out/ACCURACY.md")));
  }
}
