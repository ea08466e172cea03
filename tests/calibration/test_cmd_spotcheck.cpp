// `wec spotcheck` end to end on a tiny configuration of cases/wavestar_pto_2d.toml (dp = 0.2 m,
// 2 s of SPH, two dampings: about 20 s single-threaded): the ROM optimum, SPH runs at C_opt × the
// factors with the scene edits applied, JSON and report; the runs are reused by a second call,
// and bad input is a clear error. The physics of the comparison is checked at a real resolution
// in docs/ACCURACY.md, not here (2 s is before the wave reaches the float: the report says so).
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include "rom/device_file.hpp"
#include "rom/pitch_model.hpp"
#include "sph/scene/scene.hpp"
#include "tests/calibration/cli_helpers.hpp"
#include "tests/sph/io/temp_dir.hpp"

using wec::calibration::clitest::json_number;
using wec::calibration::clitest::read;
using wec::calibration::clitest::run_wec;
using wec::sph::io::testing::TempDir;

namespace {

// `wec spotcheck` of a shipped device file and scene (cases/) at a tiny configuration, dp =
// 0.2 m, one period averaged, one thread per run, no plot, with `options` (the wave, the end
// time); results in OUT.
std::string tiny_spotcheck(const std::string& device, const std::string& scene,
                           const std::string& options, const std::string& out) {
  const std::string cases = std::string(WECSPH_SOURCE_DIR) + "/cases/";
  return "spotcheck " + cases + device + " --scene " + cases + scene + " " + options +
         " --set domain.dp=0.2 --periods 1 --threads 1 --no-plot --out " + out;
}

}  // namespace

TEST(WecSpotcheck, RunsSphAtTheRomOptimumAndItsMultiples) {
  TempDir dir("cmd_spotcheck");
  const std::string src = WECSPH_SOURCE_DIR;
  const std::string args = tiny_spotcheck("wavestar_2d.linear-theory.toml", "wavestar_pto_2d.toml",
                                          "--H 0.1 --T 1.5 --end-time 2", dir.file("sc"));
  const std::string log = dir.file("log.txt");
  // the two runs side by side
  ASSERT_EQ(run_wec(args + " --factors 0.5,1 --jobs 2", log), 0) << read(log);
  const std::string out = read(log);
  const std::string json = read(dir.file("sc/spotcheck.json"));
  ASSERT_FALSE(json.empty()) << out;
  const double C_opt = json_number(json, "C_opt");
  ASSERT_GT(C_opt, 1e3);
  // the same C_opt as `wec optimise` on the same device and wave
  ASSERT_EQ(run_wec("optimise " + src + "/cases/wavestar_2d.linear-theory.toml --H 0.1 --T 1.5 -q",
                    dir.file("opt.txt")),
            0);
  std::smatch m;
  const std::string opt = read(dir.file("opt.txt"));
  ASSERT_TRUE(std::regex_search(opt, m, std::regex("C_opt ([0-9.e+]+)"))) << opt;
  EXPECT_NEAR(C_opt, std::stod(m[1]), 1e-4 * C_opt);

  // two SPH runs, each at C_opt × its factor, made from the edited scene
  const auto p0 = json.find("\"factor\": 0.5"), p1 = json.find("\"factor\": 1,");
  ASSERT_NE(p0, std::string::npos) << json;
  ASSERT_NE(p1, std::string::npos) << json;
  EXPECT_NEAR(json_number(json, "C", p0), 0.5 * C_opt, 1e-5 * C_opt);
  EXPECT_NEAR(json_number(json, "C", p1), C_opt, 1e-5 * C_opt);
  EXPECT_NEAR(json_number(json, "P_rom", p1), json_number(json, "P_opt"),
              1e-6 * json_number(json, "P_opt"));
  for (auto p : {p0, p1}) {
    EXPECT_TRUE(std::isfinite(json_number(json, "P_sph", p))) << json;
    EXPECT_NEAR(json_number(json, "dp", p), 0.2, 1e-12);
  }
  const std::string half = "C" + [&] {
    std::ostringstream s;
    s.precision(4);
    s << 0.5 * C_opt;
    return s.str();
  }();
  const std::string scene_half = dir.file("sc/runs/scenes/" + half + ".toml");
  // each point reports its own run (the side-by-side runs are not mixed up)
  EXPECT_NE(json.find("sc/runs/" + half + "\""), std::string::npos) << json;
  EXPECT_LT(json.find("sc/runs/" + half + "\""), p1) << json;
  // each run's own output (progress and summary) is kept beside it
  const std::string run_log = read(dir.file("sc/runs/" + half + "/run.log"));
  EXPECT_NE(run_log.find("Ran "), std::string::npos) << run_log;
  EXPECT_NE(run_log.find("particle-steps/s"), std::string::npos) << run_log;
  const toml::table t = toml::parse_file(scene_half);
  EXPECT_NEAR(t["bodies"][1]["pto"]["C"].value_or(0.0), 0.5 * C_opt, 1e-5 * C_opt);
  EXPECT_DOUBLE_EQ(t["bodies"][0]["prescribed"]["T"].value_or(0.0), 1.5);
  EXPECT_DOUBLE_EQ(t["bodies"][0]["prescribed"]["H"].value_or(0.0), 0.1);
  EXPECT_DOUBLE_EQ(t["domain"]["dp"].value_or(0.0), 0.2);
  EXPECT_NE(out.find("SPH ranks C_opt best:"), std::string::npos) << out;
  // no gauge at the float (x = 5 m) in this scene: no empty tank made, the asked H compared
  EXPECT_NE(out.find("no empty-tank run: the scene has no wave gauge at the float"),
            std::string::npos)
      << out;
  EXPECT_EQ(json.find("\"incident\""), std::string::npos) << json;
  EXPECT_FALSE(std::filesystem::exists(dir.file("sc/runs/empty_tank")));
  // 2 s is far too short for a steady wave at the float: said, not hidden
  EXPECT_NE(out.find("WARNING: the averaging window starts"), std::string::npos) << out;
  EXPECT_NE(json.find("\"window_before_steady\": true"), std::string::npos);

  // again, SPH not allowed: both runs reused, the same powers
  ASSERT_EQ(run_wec(args + " --factors 0.5,1 --no-run", log), 0) << read(log);
  const std::string json2 = read(dir.file("sc/spotcheck.json"));
  EXPECT_EQ(json_number(json2, "P_sph", json2.find("\"factor\": 1,")),
            json_number(json, "P_sph", p1));
  EXPECT_NE(json2.find("\"reused\": true"), std::string::npos);
  EXPECT_EQ(json2.find("\"reused\": false"), std::string::npos);
  // a factor never run, SPH not allowed: exit 1 naming the run
  EXPECT_EQ(run_wec(args + " --no-run --factors 1,2", log), 1);
  EXPECT_NE(read(log).find("does not exist and running SPH was not allowed"), std::string::npos)
      << read(log);
  // a scene without that body: exit 2
  EXPECT_EQ(run_wec(args + " --factors 0.5,1 --float wedge", log), 2);
  EXPECT_NE(read(log).find("no element named 'wedge'"), std::string::npos) << read(log);
  // factors without 1: exit 2
  EXPECT_EQ(run_wec(args + " --factors 0.5,2", log), 2);

  // --incident: the ROM in the wave an empty-tank run of the same tank and wave delivers (here
  // the gauge by the paddle, where 2 s of the ramp have arrived)
  const std::string empty = dir.file("empty");
  ASSERT_EQ(run_wec("run " + src + "/cases/wave_tank_2d.toml --quiet --threads 1 --out " + empty +
                        " --set domain.dp=0.2 --set bodies.paddle.prescribed.H=0.1 --set "
                        "bodies.paddle.prescribed.T=1.5 --set time.end=2",
                    log),
            0)
      << read(log);
  const std::string inc = " --incident " + empty + " --gauge eta_p1";
  ASSERT_EQ(run_wec(args + " --factors 0.5,1 --no-run" + inc, log), 0) << read(log);
  const std::string j3 = read(dir.file("sc/spotcheck.json"));
  const std::string out3 = read(log);
  EXPECT_NE(out3.find("incident wave at the float: H "), std::string::npos) << out3;
  const auto at = j3.find("\"incident\"");
  ASSERT_NE(at, std::string::npos) << j3;
  const double H_in = json_number(j3, "H", at);
  EXPECT_GT(H_in, 0.0);
  EXPECT_LT(H_in, 0.1);  // still ramping up
  EXPECT_NEAR(json_number(j3, "H_compared"), H_in, 1e-12);
  // the runs cover the SPH averaging window: the same window
  EXPECT_NE(j3.find("\"same_window_as_sph\": true"), std::string::npos) << j3;
  const auto q1 = j3.find("\"factor\": 1,");
  const double P_in = json_number(j3, "P_rom", q1),
               P_asked = json_number(j3, "P_rom_target_wave", q1);
  EXPECT_NEAR(P_asked, json_number(j3, "P_opt"), 1e-6 * P_asked);
  // at these heights the ROM's power goes nearly as H²
  EXPECT_NEAR(P_in / P_asked, (H_in / 0.1) * (H_in / 0.1), 0.03 * P_in / P_asked);
  EXPECT_NEAR(json_number(j3, "rel_diff", q1),
              (P_in - json_number(j3, "P_sph", q1)) / json_number(j3, "P_sph", q1), 1e-9);
  // the study reads the wave the ROM ran in
  const toml::table st = toml::parse_file(dir.file("sc/spotcheck.toml"));
  EXPECT_NEAR(st["H"].value_or(0.0), H_in, 1e-9);
  EXPECT_DOUBLE_EQ(st["H_asked"].value_or(0.0), 0.1);
  // an incident run of another wave, one with the float in it, or no gauge: exit 2, said why,
  // before any SPH
  std::string other_wave = args;
  other_wave.replace(other_wave.find("--H 0.1 "), 8, "--H 0.12 ");
  EXPECT_EQ(run_wec(other_wave + " --factors 0.5,1 --no-run" + inc, log), 2);
  EXPECT_NE(read(log).find("its wave maker makes H = 0.1 m, T = 1.5 s"), std::string::npos)
      << read(log);
  EXPECT_EQ(run_wec(args + " --factors 0.5,1 --no-run --gauge eta_p1 --incident " +
                        dir.file("sc/runs/" + half),
                    log),
            2);
  EXPECT_NE(read(log).find("it has the body 'float'"), std::string::npos) << read(log);
  EXPECT_EQ(run_wec(args + " --factors 0.5,1 --no-run --incident " + empty, log), 2);
  EXPECT_NE(read(log).find("--incident needs --gauge"), std::string::npos) << read(log);
  EXPECT_EQ(run_wec(args + " --factors 0.5,1 --no-run --incident " + empty + " --gauge nope", log),
            2);
  EXPECT_NE(read(log).find("no series 'nope'"), std::string::npos) << read(log);
}

// Without --incident, a scene with a wave gauge at the float (cases/wavestar_pto_relax_2d.toml:
// eta_5 at the float's axis, x = 5 m) gets its empty-tank run made as one more job: the same
// tank, wave, dp and end time without the float; the ROM runs in the wave measured there, as
// with --incident; the run is reused by the next call. dp = 0.2 m, 4 s, one factor: two short
// SPH runs (the wave has begun to reach the float).
TEST(WecSpotcheck, MakesItsOwnEmptyTankRunWhenTheSceneHasAGaugeAtTheFloat) {
  TempDir dir("cmd_spotcheck_empty");
  const std::string args =
      tiny_spotcheck("wavestar_2d_coarse.sph.toml", "wavestar_pto_relax_2d.toml",
                     "--H 0.1 --T 1.7 --end-time 4 --factors 1 --jobs 2", dir.file("sc"));
  const std::string log = dir.file("log.txt");
  ASSERT_EQ(run_wec(args, log), 0) << read(log);
  const std::string out = read(log);
  // said, and run as a job like the float's (its own progress line)
  EXPECT_NE(out.find("incident wave: the empty tank (the scene without 'float'), gauge 'eta_5'"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("'empty_tank'"), std::string::npos) << out;
  EXPECT_NE(out.find("incident wave at the float: H "), std::string::npos) << out;
  const std::string json = read(dir.file("sc/spotcheck.json"));
  const auto at = json.find("\"incident\"");
  ASSERT_NE(at, std::string::npos) << json;
  EXPECT_NE(json.find("\"made_by_spotcheck\": true", at), std::string::npos) << json;
  EXPECT_NE(json.find("\"gauge\": \"eta_5\"", at), std::string::npos) << json;
  EXPECT_NE(json.find("sc/runs/empty_tank/run.h5", at), std::string::npos) << json;
  const double H_in = json_number(json, "H", at);
  EXPECT_GT(H_in, 0.0);
  EXPECT_LT(H_in, 0.1);  // the front of the wave
  EXPECT_NEAR(json_number(json, "H_compared"), H_in, 1e-12);
  EXPECT_NE(json.find("\"same_window_as_sph\": true"), std::string::npos) << json;

  // the empty tank: the float's scene and edits without the float and its probe
  const std::string empty_scene = dir.file("sc/runs/scenes/empty_tank.toml");
  EXPECT_NO_THROW(wec::sph::load_scene(empty_scene)) << read(empty_scene);
  const toml::table t = toml::parse_file(empty_scene);
  EXPECT_FALSE(t.contains("bodies")) << t;
  const auto* probes = t["probes"].as_array();
  ASSERT_TRUE(probes);
  bool gauge = false;
  for (const auto& p : *probes) {
    EXPECT_FALSE((*p.as_table())["body"]) << *p.as_table();
    gauge = gauge || (*p.as_table())["name"].value_or(std::string()) == "eta_5";
  }
  EXPECT_TRUE(gauge) << t;
  EXPECT_DOUBLE_EQ(t["effects"]["wave_relaxation_zone"]["H"].value_or(0.0), 0.1);
  EXPECT_DOUBLE_EQ(t["effects"]["wave_relaxation_zone"]["T"].value_or(0.0), 1.7);
  EXPECT_DOUBLE_EQ(t["domain"]["dp"].value_or(0.0), 0.2);
  EXPECT_DOUBLE_EQ(t["time"]["end"].value_or(0.0), 4.0);

  // the same run given as --incident: the same comparison
  ASSERT_EQ(
      run_wec(args + " --no-run --incident " + dir.file("sc/runs/empty_tank") + " --gauge eta_5",
              log),
      0)
      << read(log);
  const std::string given = read(dir.file("sc/spotcheck.json"));
  EXPECT_EQ(json_number(given, "H_compared"), H_in);
  EXPECT_EQ(json_number(given, "P_rom", given.find("\"factor\": 1,")),
            json_number(json, "P_rom", json.find("\"factor\": 1,")));
  EXPECT_NE(given.find("\"made_by_spotcheck\": false"), std::string::npos) << given;

  // again, SPH not allowed: the empty tank is reused
  ASSERT_EQ(run_wec(args + " --no-run", log), 0) << read(log);
  const std::string again = read(dir.file("sc/spotcheck.json"));
  EXPECT_NE(again.find("\"reused\": true", again.find("\"incident\"")), std::string::npos) << again;
  EXPECT_EQ(json_number(again, "H_compared"), H_in);
  // another gauge of the scene: the same run, that gauge's wave
  ASSERT_EQ(run_wec(args + " --no-run --gauge eta_3", log), 0) << read(log);
  const std::string eta3 = read(dir.file("sc/spotcheck.json"));
  EXPECT_NE(eta3.find("\"gauge\": \"eta_3\""), std::string::npos) << eta3;
  EXPECT_NE(json_number(eta3, "H_compared"), H_in);
  // --no-incident: no empty tank, the asked H
  ASSERT_EQ(run_wec(args + " --no-run --no-incident", log), 0) << read(log);
  const std::string none = read(dir.file("sc/spotcheck.json"));
  EXPECT_EQ(none.find("\"incident\""), std::string::npos) << none;
  EXPECT_EQ(json_number(none, "H_compared"), 0.1);
  // a gauge the scene does not have, or both --incident and --no-incident: exit 2, said why
  EXPECT_EQ(run_wec(args + " --no-run --gauge nope", log), 2);
  EXPECT_NE(read(log).find("--gauge nope: "), std::string::npos) << read(log);
  EXPECT_EQ(run_wec(args + " --no-run --no-incident --gauge eta_5 --incident " +
                        dir.file("sc/runs/empty_tank"),
                    log),
            2);
  EXPECT_NE(read(log).find("--no-incident and --incident"), std::string::npos) << read(log);
}

// The device file's end stops reach every SPH run: the derived scenes' PTO has the stops the ROM
// models (its stiffness the file's, or the automatic one), and a scene with stops the device
// file lacks is refused before any SPH. No SPH is run (--no-run: the scenes are written first).
TEST(WecSpotcheck, TheDeviceFilesEndStopsGoToTheSphScenes) {
  TempDir dir("cmd_spotcheck_stops");
  const std::string src = WECSPH_SOURCE_DIR;
  const std::string device = src + "/cases/wavestar_2d.linear-theory.toml";
  const std::string args = "spotcheck " + device + " --scene " + src +
                           "/cases/wavestar_pto_2d.toml --H 0.1 --T 1.5 --set domain.dp=0.2 " +
                           "--factors 1 --no-run --no-plot --out " + dir.file("sc");
  const std::string stops = " --device-set 'pto.end_stops=[-0.25, 0.375]'";
  const std::string log = dir.file("log.txt");
  // --no-run: the missing run is an error, after the scenes are written
  auto derived_pto = [&](const std::string& device_sets) {
    std::filesystem::remove_all(dir.file("sc"));
    EXPECT_EQ(run_wec(args + device_sets, log), 1) << read(log);
    EXPECT_NE(read(log).find("running SPH was not allowed"), std::string::npos) << read(log);
    const auto scenes = std::filesystem::path(dir.file("sc/runs/scenes"));
    EXPECT_TRUE(std::filesystem::is_directory(scenes)) << read(log);
    for (const auto& e : std::filesystem::directory_iterator(scenes)) {
      // the scene reader takes the stops as written
      EXPECT_NO_THROW(wec::sph::load_scene(e.path().string())) << e.path();
      const toml::table scene = toml::parse_file(e.path().string());
      if (const auto* pto = scene["bodies"][1]["pto"].as_table()) return toml::table(*pto);
    }
    return toml::table{};
  };
  const toml::table given = derived_pto(stops +
                                        " --device-set pto.end_stop_stiffness=2.5e5"
                                        " --device-set pto.end_stop_damping=1200");
  const auto* range = given["end_stops"].as_array();
  ASSERT_TRUE(range) << given;
  EXPECT_EQ((*range)[0].value_or(0.0), -0.25);
  EXPECT_EQ((*range)[1].value_or(0.0), 0.375);
  EXPECT_EQ(given["end_stop_stiffness"].value_or(0.0), 2.5e5);
  EXPECT_EQ(given["end_stop_damping"].value_or(-1.0), 1200.0);
  // the automatic stiffness is the ROM's: 100 × the hydrostatic stiffness at θ_eq
  const toml::table automatic = derived_pto(stops);
  const wec::rom::Device d = wec::rom::read_device_file(device, {"pto.end_stops=[-0.25, 0.375]"});
  const wec::rom::PitchModel model(d, wec::rom::Fidelity::parse(d.fidelity),
                                   wec::rom::Excitation::regular(d.hydro, 0.1, 1.5, 3.0));
  EXPECT_GT(model.hydrostatic_stiffness(), 0.0);
  EXPECT_DOUBLE_EQ(automatic["end_stop_stiffness"].value_or(0.0),
                   100.0 * model.hydrostatic_stiffness());
  EXPECT_EQ(automatic["end_stop_damping"].value_or(-1.0), 0.0);
  // without stops in the device file, the scene's PTO has none
  EXPECT_FALSE(derived_pto("").contains("end_stops"));
  // a scene with stops the device file lacks: exit 2, before any SPH
  EXPECT_EQ(run_wec(args + " --set 'bodies.float.pto.end_stops=[0.1, 0.5]'"
                           " --set bodies.float.pto.end_stop_stiffness=1e5",
                    log),
            2);
  EXPECT_NE(read(log).find("has end stops and the device file"), std::string::npos) << read(log);
}

// --factors given twice is a usage error (before: the two lists were joined), before any ROM or
// SPH work.
TEST(WecSpotcheck, FactorsAreGivenOnce) {
  TempDir dir("cmd_spotcheck_factors");
  const std::string src = WECSPH_SOURCE_DIR;
  const std::string args = "spotcheck " + src + "/cases/wavestar_2d.linear-theory.toml --scene " +
                           src + "/cases/wavestar_pto_2d.toml --no-run --no-plot --out " +
                           dir.file("sc");
  const std::string log = dir.file("log.txt");
  EXPECT_NE(run_wec(args + " --factors 0.5,1 --factors 2", log), 0);
  EXPECT_NE(read(log).find("--factors: At Most 1 required but received 2"), std::string::npos)
      << read(log);
  EXPECT_FALSE(std::filesystem::exists(dir.file("sc")));
  EXPECT_NE(run_wec(args + " --factors 0.5,one", log), 0);
  EXPECT_NE(read(log).find("--factors: 'one' is not a number"), std::string::npos) << read(log);
}
