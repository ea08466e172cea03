// `wec scene show`: a scene file or the scene a run ran, its edits applied by the one edit
// engine (common/input/parameter_dictionary.hpp), and tools/plot_validation.py, which reads a
// forced run's period through it instead of parsing `# --set` lines itself. The run is a
// synthetic run.h5 (RunWriter, no SPH): a scene whose text says T = 2 s and whose `--set` edit
// says 1.25 s, and a pitch moment of known damping at 1.25 s.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include "common/input/parameter_dictionary.hpp"
#include "sph/io/run_writer.hpp"
#include "tests/calibration/cli_helpers.hpp"
#include "tests/sph/io/temp_dir.hpp"

using wec::calibration::clitest::read;
using wec::calibration::clitest::run_wec;
using wec::sph::io::testing::TempDir;

namespace {

const std::string kScene =
    "[domain]\ndim = 2\ndp = 0.1\n\n[[bodies]]\nname = \"float\"\nmotion = \"prescribed\"\n\n"
    "[bodies.prescribed]\nperiod = 2.0\namplitude = 0.1\n\n[[probes]]\nkind = \"body\"\n"
    "body = \"float\"\n";

// DIR/run.h5 of a forced run at period T whose stored scene is kScene with `edits` (stored as
// `wec run --set` stores them): θ = a sin ωt, fluid moment −(K θ + B θ').
void synthetic_forced_run(const std::string& dir, const std::vector<std::string>& edits, double T,
                          double K, double B) {
  auto d = wec::input::Dictionary::from_string(kScene, "forced.toml");
  for (const auto& e : edits) d->set(e);
  wec::sph::io::RunWriter w =
      wec::sph::io::RunWriter::create(dir, {d->text(), "test", 2, 0.1, 0.12, 20, 1000},
                                      {{"float.theta", "rad"}, {"float.moment_fluid", "N m"}});
  const double a = 0.1, omega = 2 * std::numbers::pi / T;
  for (int k = 0; k <= 8000; ++k) {
    const double t = 1e-3 * k, th = a * std::sin(omega * t), dth = a * omega * std::cos(omega * t);
    const double values[2] = {th, -(K * th + B * dth)};
    w.append(t, values);
  }
  w.flush();
}

}  // namespace

TEST(WecScene, ShowsAFileOrARunsSceneWithItsEditsApplied) {
  TempDir dir("cmd_scene");
  const std::string log = dir.file("log.txt");
  const std::string scene = dir.file("forced.toml");
  { std::ofstream(scene) << kScene; }
  // a file, edited by --set: the value asked for, as JSON or TOML
  ASSERT_EQ(run_wec("scene show " + scene +
                        " --set bodies.float.prescribed.period=1.5 --key "
                        "bodies.float.prescribed.period --json",
                    log),
            0)
      << read(log);
  EXPECT_EQ(std::stod(read(log)), 1.5);
  ASSERT_EQ(run_wec("scene show " + scene + " --key probes.0.body", log), 0) << read(log);
  EXPECT_EQ(read(log), "'float'\n");  // a TOML string
  // the whole scene, parsed back: the edit applied, the rest as written
  ASSERT_EQ(run_wec("scene show " + scene + " --set domain.dp=0.05", log), 0) << read(log);
  const toml::table whole = toml::parse(read(log));
  EXPECT_EQ(whole["domain"]["dp"].value_or(0.0), 0.05);
  EXPECT_EQ(whole["bodies"][0]["prescribed"]["period"].value_or(0.0), 2.0);

  // a run (its folder or its run.h5): the stored text with its `# --set` edits applied
  const std::string run = dir.file("run");
  synthetic_forced_run(run, {"bodies.float.prescribed.period=1.25", "domain.dp=0.08"}, 1.25, 900.0,
                       150.0);
  for (const std::string& source : {run, run + "/run.h5"}) {
    ASSERT_EQ(run_wec("scene show " + source + " --key bodies.float.prescribed.period", log), 0)
        << read(log);
    EXPECT_EQ(std::stod(read(log)), 1.25);
  }
  ASSERT_EQ(run_wec("scene show " + run + " --json", log), 0) << read(log);
  EXPECT_EQ(std::system(("/usr/bin/python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); "
                         "sys.exit(d[\"domain\"][\"dp\"] != 0.08 or "
                         "d[\"bodies\"][0][\"prescribed\"][\"period\"] != 1.25)' " +
                         log)
                            .c_str()),
            0)
      << read(log);

  // bad input: exit 2, saying what
  EXPECT_EQ(run_wec("scene show " + run + " --key bodies.float.prescribed.phase", log), 2);
  EXPECT_NE(read(log).find("there is no key 'bodies.float.prescribed.phase'"), std::string::npos)
      << read(log);
  EXPECT_EQ(run_wec("scene show " + run + " --key bodies.wedge.mass", log), 2);
  EXPECT_NE(read(log).find("no element named 'wedge'"), std::string::npos) << read(log);
  EXPECT_EQ(run_wec("scene show " + scene + " --set time.end=1", log), 2);
  EXPECT_NE(read(log).find("there is no table 'time'"), std::string::npos) << read(log);
  EXPECT_EQ(run_wec("scene show " + dir.str(), log), 2);  // a folder without a run
  EXPECT_NE(read(log).find("run.h5"), std::string::npos) << read(log);

  // tools/plot_validation.py forced takes the period the run ran (1.25 s, the --set edit, not the
  // text's 2 s) from `wec scene show`: the damping it finds is the synthetic one
  const std::string tool = std::string("/usr/bin/python3 ") + WECSPH_SOURCE_DIR +
                           "/tools/plot_validation.py forced " + run + " --wec " + WECSPH_WEC_EXE;
  ASSERT_EQ(std::system((tool + " > " + log + " 2>&1").c_str()), 0) << read(log);
  const std::string out = read(log);
  EXPECT_NE(out.find("T = 1.25 s"), std::string::npos) << out;
  const auto at = out.find("B_eq = ");
  ASSERT_NE(at, std::string::npos) << out;
  EXPECT_NEAR(std::stod(out.substr(at + 7)), 150.0, 0.5) << out;
  const auto re = out.find("Re Z = ");
  ASSERT_NE(re, std::string::npos) << out;
  EXPECT_NEAR(std::stod(out.substr(re + 7)), 900.0, 3.0) << out;
}
