#include "calibration/calibrate.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include "calibration/calibration_error.hpp"
#include "calibration/run_record.hpp"
#include "calibration/run_store.hpp"
#include "sph/io/run_writer.hpp"
#include "sph/scene/scene.hpp"
#include "tests/calibration/synthetic_noise.hpp"
#include "tests/calibration/synthetic_plan.hpp"
#include "tests/sph/io/temp_dir.hpp"

using namespace wec::calibration;
using wec::sph::io::testing::TempDir;

namespace {

BodyModel body_of(const synthetic::Truth& t) {
  return {
      t.inertia, [t](double th) { return t.hs(th); }, [](double w) { return w * w / 9.81; }, {}};
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace

TEST(Calibrate, SyntheticPlanRecoversTheTableAndWritesProvenance) {
  TempDir dir("calibrate_full");
  const synthetic::Truth truth;
  synthetic::write_synthetic_calibration(dir.str(), truth);
  const CalibrationPlan plan = read_calibration_plan(dir.file("plan.toml"));
  ASSERT_EQ(plan.runs.size(), 2u + 5u * 2u + 5u + 1u);
  std::ostringstream log;
  const auto runs = obtain_runs(plan, {}, truth.version, log);
  for (const auto& r : runs) EXPECT_TRUE(r.reused);
  const CalibrationResult res = calibrate(plan, runs, body_of(truth), "0.1.0 (commit test)");
  EXPECT_TRUE(res.problems.empty()) << calibration_summary(res);

  // free decay: the constants at ω_n and B_q
  EXPECT_NEAR(res.decay.parameters.added_inertia, truth.decay_added, 0.01 * truth.decay_added);
  EXPECT_NEAR(res.decay.parameters.linear_damping, truth.decay_damping, 0.01 * truth.decay_damping);
  EXPECT_NEAR(res.decay.parameters.quadratic_damping, truth.quadratic, 0.01 * truth.quadratic);
  // the table, ascending in ω
  const auto& t = res.table;
  ASSERT_EQ(t.omega.size(), 5u);
  for (std::size_t i = 0; i < t.omega.size(); ++i) {
    const double w = t.omega[i];
    if (i > 0) {
      EXPECT_GT(w, t.omega[i - 1]);
    }
    EXPECT_NEAR(t.added_inertia[i], truth.added(w), 0.01 * truth.added(w)) << "omega " << w;
    EXPECT_NEAR(t.radiation_damping[i], truth.damping(w), 0.01 * truth.damping(w)) << w;
    EXPECT_NEAR(t.excitation_amplitude[i], truth.x_amp(w), 0.01 * truth.x_amp(w)) << w;
    EXPECT_NEAR(t.excitation_phase[i], truth.x_phase(w), 0.01) << w;
    // the amplitude split agrees with the free-decay B_q
    EXPECT_NEAR(res.split[i].quadratic, truth.quadratic, 0.02 * truth.quadratic) << w;
  }
  EXPECT_NEAR(t.quadratic_damping, truth.quadratic, 0.01 * truth.quadratic);
  EXPECT_DOUBLE_EQ(t.added_inertia_inf, t.added_inertia.back());

  // the device file: starting tables kept, hydrodynamics replaced, provenance lists every run
  std::ifstream in(dir.file("device.toml"));
  const std::string base((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string text = device_file_text(base, t, res.provenance, {"test header"});
  const toml::table out = toml::parse(text);
  EXPECT_EQ(out["device"]["radius"].value_or(0.0), 0.5);
  EXPECT_EQ(out["water"]["depth"].value_or(0.0), 3.0);
  EXPECT_EQ(out["hydrodynamics"]["omega"].as_array()->size(), 5u);
  EXPECT_EQ(out["provenance"]["geometry"].value_or(std::string()), "synthetic");
  const std::string runs_line = out["provenance"]["runs"].value_or(std::string());
  for (const auto& r : plan.runs) EXPECT_NE(runs_line.find(r.name), std::string::npos) << r.name;
  EXPECT_NE(runs_line.find("dp 0.02 m"), std::string::npos);
  // every run's cost too (synthetic records carry no thread count: each reads "no summary")
  const std::string costs = out["provenance"]["run_costs"].value_or(std::string());
  for (const auto& r : plan.runs) EXPECT_NE(costs.find(r.name + ": "), std::string::npos) << costs;
  EXPECT_NE(costs.find("CPU hours in all"), std::string::npos) << costs;
  EXPECT_NE(out["provenance"]["quadratic_damping"].value_or(std::string()).find("residual"),
            std::string::npos);
  EXPECT_EQ(out["provenance"]["added_inertia"].value_or(std::string()).find("to be replaced"),
            std::string::npos);
  EXPECT_FALSE(out["provenance"]["problems"]);
}

TEST(Calibrate, MismatchedOrMissingRunsAreClearErrors) {
  TempDir dir("calibrate_mismatch");
  synthetic::Truth truth;
  synthetic::write_synthetic_calibration(dir.str(), truth);
  const CalibrationPlan plan = read_calibration_plan(dir.file("plan.toml"));
  std::ostringstream log;
  // another commit of the same release is reused unless the plan insists
  EXPECT_NO_THROW(obtain_runs(plan, {}, "0.1.0 (commit other)", log));
  CalibrationPlan strict = plan;
  strict.same_commit = true;
  EXPECT_NE(message_of([&] {
              obtain_runs(strict, {}, "0.1.0 (commit other)", log);
            }).find("was made by wec '0.1.0 (commit synthetic)'"),
            std::string::npos);
  EXPECT_NE(
      message_of([&] { obtain_runs(plan, {}, "0.2.0 (commit x)", log); }).find("cannot be reused"),
      std::string::npos);
  // another resolution
  CalibrationPlan finer = plan;
  finer.dp = 0.01;
  EXPECT_NE(message_of([&] {
              obtain_runs(finer, {}, truth.version, log);
            }).find("dp = 0.02 m, the plan asks for 0.01 m"),
            std::string::npos);
  // a scene edited after its run was made
  synthetic::write_file(dir.file("scenes/decay_60.toml"), "[case]\nname = \"changed\"\n");
  const std::string scene_error = message_of([&] { obtain_runs(plan, {}, truth.version, log); });
  EXPECT_NE(scene_error.find("run 'decay_60'"), std::string::npos) << scene_error;
  EXPECT_NE(scene_error.find("different scene"), std::string::npos) << scene_error;
  // a comment-only change is the same scene
  synthetic::write_file(dir.file("scenes/decay_60.toml"),
                        synthetic::scene_text("decay_60") + "# a comment\n");
  EXPECT_NO_THROW(obtain_runs(plan, {}, truth.version, log));
  // a missing run without a launcher, then with one
  std::filesystem::remove_all(dir.file("runs/decay_150"));
  EXPECT_NE(message_of([&] {
              obtain_runs(plan, {}, truth.version, log);
            }).find("does not exist and running SPH was not allowed"),
            std::string::npos);
  int launched = 0;
  const RunLauncher relaunch = [&](const std::string& scene, const std::string& out, bool resume) {
    EXPECT_FALSE(resume);
    ++launched;
    EXPECT_NE(scene.find("decay_150.toml"), std::string::npos);
    EXPECT_NE(out.find("runs/decay_150"), std::string::npos);
    synthetic::write_synthetic_calibration(dir.str(), truth);  // rewrites every run
  };
  const auto runs = obtain_runs(plan, relaunch, truth.version, log);
  EXPECT_EQ(launched, 1);
  EXPECT_FALSE(runs[1].reused);
  // a launcher that writes nothing
  std::filesystem::remove_all(dir.file("runs/decay_150"));
  EXPECT_NE(message_of([&] {
              obtain_runs(
                  plan, [](const std::string&, const std::string&, bool) {}, truth.version, log);
            }).find("without writing"),
            std::string::npos);
}

namespace {

// decay_150 of a synthetic plan stopped half-way: `killed` leaves no end-of-run summary (a
// killed process), else the summary of a run stopped by a signal at 0.6 s of 1 s. Without a
// checkpoint it is refused; with one it is continued, not reused.
void expect_continued_not_reused(const TempDir& dir, bool killed) {
  const synthetic::Truth truth;
  synthetic::write_synthetic_calibration(dir.str(), truth);
  const CalibrationPlan plan = read_calibration_plan(dir.file("plan.toml"));
  const std::string run = dir.file("runs/decay_150");
  std::filesystem::copy_file(run + "/run.h5", dir.file("finished.h5"),
                             std::filesystem::copy_options::overwrite_existing);
  synthetic::write_run(
      dir.str(), "decay_150", truth, {"float.theta"}, 1.0, 0.01,
      [](double) { return std::vector<double>{0.0}; }, !killed, killed ? std::nan("") : 0.6);
  const RunRecord stopped = read_run_record(run);
  EXPECT_FALSE(stopped.finished());
  if (!killed) {  // the summary is there, and says where the run got to
    EXPECT_DOUBLE_EQ(stopped.end_time, 0.6);
    EXPECT_FALSE(std::isnan(stopped.wall_seconds));
  }
  std::ostringstream log;
  EXPECT_NE(message_of([&] { obtain_runs(plan, {}, truth.version, log); }).find("no checkpoint"),
            std::string::npos);
  synthetic::write_file(run + "/checkpoint.h5", "stands for a checkpoint");
  EXPECT_NE(message_of([&] {
              obtain_runs(plan, {}, truth.version, log);
            }).find("is unfinished and running SPH was not allowed"),
            std::string::npos);
  int resumed = 0;
  const RunLauncher resume = [&](const std::string& scene, const std::string& out, bool again) {
    EXPECT_TRUE(again);
    EXPECT_NE(scene.find("decay_150.toml"), std::string::npos);
    ++resumed;
    std::filesystem::copy_file(dir.file("finished.h5"), out + "/run.h5",
                               std::filesystem::copy_options::overwrite_existing);
  };
  const auto runs = obtain_runs(plan, resume, truth.version, log);
  EXPECT_EQ(resumed, 1);
  EXPECT_FALSE(runs[1].reused);
  EXPECT_TRUE(read_run_record(run).finished());
  EXPECT_NE(log.str().find("resuming"), std::string::npos) << log.str();
}

}  // namespace

TEST(Calibrate, AnUnfinishedRunIsContinuedFromItsCheckpoint) {
  TempDir dir("calibrate_resume");
  expect_continued_not_reused(dir, true);
  // a continuation that still does not finish is an error, not a fit of half a record
  const synthetic::Truth truth;
  const CalibrationPlan plan = read_calibration_plan(dir.file("plan.toml"));
  synthetic::write_run(
      dir.str(), "decay_150", truth, {"float.theta"}, 1.0, 0.01,
      [](double) { return std::vector<double>{0.0}; }, false);
  synthetic::write_file(dir.file("runs/decay_150/checkpoint.h5"), "stands for a checkpoint");
  std::ostringstream log;
  const std::string unfinished = message_of([&] {
    obtain_runs(
        plan, [](const std::string&, const std::string&, bool) {}, truth.version, log);
  });
  EXPECT_NE(unfinished.find("without its end-of-run summary"), std::string::npos) << unfinished;
}

// A run stopped by SIGTERM writes its summary too (wall time, end_time short of the target): it
// must be continued, not fitted as if complete (the 3D plan reused two such runs, 8.9 s of 11.2).
TEST(Calibrate, ARunStoppedByASignalIsContinuedNotReused) {
  TempDir dir("calibrate_stopped");
  expect_continued_not_reused(dir, false);
}

// Files written before `target_end_time` existed: the scene's [time] end stands for it, with the
// run's `--set` edits (listed as trailing comments, as `wec run` stores them) applied.
TEST(RunRecord, FilesWithoutTargetEndTimeCompareWithTheScenesEnd) {
  TempDir dir("run_record_scene_end");
  auto write = [&](const std::string& name, const std::string& scene) {
    auto w = wec::sph::io::RunWriter::create(dir.file(name), {scene, "v", 3, 0.2, 0.4, 50, 1000},
                                             {{"float.theta", "rad"}});
    const std::vector<double> row{0.0};
    w.append(0.0, row);
    w.append(8.9, row);
    w.set_attribute("wall_seconds", 10.0);
    w.set_attribute("end_time", 8.9);
    w.flush();
  };
  write("short", "[time]\nend = 11.2\n");
  write("whole", "[time]\nend = 8.9\n");
  write("edited", "[time]\nend = 11.2\n\n# --set time.end=8.9");
  write("edited_longer", "[time]\nend = 8.9\n\n# --set time.end=11.2");
  write("edited_elsewhere", "[time]\nend = 11.2\n\n# --set domain.dp=0.1");
  write("no_end", "[case]\nname = \"x\"\n");
  EXPECT_FALSE(read_run_record(dir.file("short")).finished());
  EXPECT_TRUE(read_run_record(dir.file("whole")).finished());
  EXPECT_TRUE(read_run_record(dir.file("edited")).finished());
  EXPECT_FALSE(read_run_record(dir.file("edited_longer")).finished());
  EXPECT_FALSE(read_run_record(dir.file("edited_elsewhere")).finished());
  EXPECT_TRUE(read_run_record(dir.file("no_end")).finished());
}

TEST(Calibrate, MissingRunsAreMadeSideBySideWithJobs) {
  TempDir dir("calibrate_jobs");
  const synthetic::Truth truth;
  synthetic::write_synthetic_calibration(dir.str(), truth);
  CalibrationPlan plan = read_calibration_plan(dir.file("plan.toml"), {"sph.jobs=3"});
  ASSERT_EQ(plan.jobs, 3);
  // four runs missing: a launcher that takes a while puts each back from a saved copy
  const std::vector<std::string> missing{"decay_60", "decay_150", "forced_T190_a120", "fixed_T250"};
  for (const auto& name : missing) {
    std::filesystem::copy_file(dir.file("runs/" + name + "/run.h5"), dir.file(name + ".h5"));
    std::filesystem::remove_all(dir.file("runs/" + name));
  }
  std::atomic<int> running{0}, most{0}, launched{0};
  const RunLauncher slow = [&](const std::string&, const std::string& out, bool) {
    const int now = ++running;
    for (int seen = most; now > seen && !most.compare_exchange_weak(seen, now);) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const std::string name = std::filesystem::path(out).filename().string();
    std::filesystem::create_directories(out);
    std::filesystem::copy_file(dir.file(name + ".h5"), out + "/run.h5");
    ++launched;
    --running;
  };
  std::ostringstream log;
  const auto runs = obtain_runs(plan, slow, truth.version, log);
  EXPECT_EQ(launched, 4);
  EXPECT_GE(most, 2) << "no two runs were made at the same time";
  EXPECT_LE(most, 3);
  ASSERT_EQ(runs.size(), plan.runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(runs[i].planned, &plan.runs[i]);  // plan order kept
    const bool made = std::find(missing.begin(), missing.end(), plan.runs[i].name) != missing.end();
    EXPECT_EQ(runs[i].reused, !made) << plan.runs[i].name;
  }
  // a failing run is reported, and no run after it is started (one job: deterministic order)
  for (const auto& name : missing) std::filesystem::remove_all(dir.file("runs/" + name));
  plan.jobs = 1;
  launched = 0;
  const RunLauncher fails_on_forced = [&](const std::string& scene, const std::string& out,
                                          bool resume) {
    if (scene.find("forced_T190_a120") != std::string::npos)
      throw CalibrationError("SPH run failed on purpose");
    slow(scene, out, resume);
  };
  EXPECT_NE(message_of([&] {
              obtain_runs(plan, fails_on_forced, truth.version, log);
            }).find("failed on purpose"),
            std::string::npos);
  EXPECT_EQ(launched, 2);  // the two decays before it; fixed_T250 after it was not started
  EXPECT_FALSE(std::filesystem::exists(dir.file("runs/fixed_T250/run.h5")));
}

TEST(Calibrate, PoorFitsAndNegativeDampingAreReported) {
  TempDir dir("calibrate_poor");
  synthetic::Truth truth;
  truth.quadratic = 0.0;
  synthetic::write_synthetic_calibration(dir.str(), truth);
  CalibrationPlan plan = read_calibration_plan(dir.file("plan.toml"));
  std::ostringstream log;
  auto runs = obtain_runs(plan, {}, truth.version, log);
  // a moment record that is mostly noise, a damping that is negative at one period
  for (auto& r : runs)
    if (r.planned->name == "forced_T150_a50") {
      auto& m = r.record.series["float.moment_fluid"];
      synthetic::add_noise(m, 5000.0, 1);
    }
  for (auto& r : runs)
    if (r.planned->kind == RunKind::forced && r.planned->period == 3.5) {
      const double w = 2 * synthetic::pi / 3.5;
      auto& m = r.record.series["float.moment_fluid"];
      const auto& th = r.record.series["float.theta"];
      const double a = r.planned->name.find("a50") != std::string::npos ? 0.05 : 0.12;
      // add +2B θ' so that the measured damping is −B
      for (std::size_t i = 0; i < m.size(); ++i) {
        const double v = a * w * std::cos(w * r.record.time[i]);
        m[i] += 2.0 * truth.damping(w) * v;
        (void)th;
      }
    }
  const CalibrationResult res = calibrate(plan, runs, body_of(truth), "test");
  const std::string summary = calibration_summary(res);
  EXPECT_NE(summary.find("POOR FIT: forced 'forced_T150_a50': moment residual"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("POOR FIT: negative radiation damping"), std::string::npos) << summary;
  EXPECT_NE(res.provenance.at("problems").find("negative radiation damping"), std::string::npos);
}

TEST(Calibrate, AnAddedStiffnessKeepsTheTotalInertiaPositive) {
  // a float 80% stiffer than its hydrostatics, band-constant I_a: taken as inertia, the spring
  // makes I + I_a negative at the long periods (and is a problem); split off as ΔK
  // (calibration.added_stiffness = "forced") the table and the decay fit are the truth's
  TempDir dir("calibrate_added_stiffness");
  synthetic::Truth truth;
  truth.added_stiffness = 4000.0;
  truth.added_variation = 0.0;
  truth.decay_added = truth.added(0.0);
  synthetic::write_synthetic_calibration(dir.str(), truth);
  std::ostringstream log;
  const CalibrationPlan as_inertia = read_calibration_plan(dir.file("plan.toml"));
  const auto runs = obtain_runs(as_inertia, {}, truth.version, log);
  const CalibrationResult lumped = calibrate(as_inertia, runs, body_of(truth), "test");
  const std::string all = calibration_summary(lumped);
  EXPECT_NE(all.find("total inertia I + I_a"), std::string::npos) << all;
  EXPECT_EQ(lumped.table.added_stiffness, 0.0);

  const CalibrationPlan plan =
      read_calibration_plan(dir.file("plan.toml"), {"calibration.added_stiffness=\"forced\""});
  const CalibrationResult res = calibrate(plan, runs, body_of(truth), "test");
  EXPECT_TRUE(res.problems.empty()) << calibration_summary(res);
  EXPECT_NEAR(res.table.added_stiffness, truth.added_stiffness, 0.01 * truth.added_stiffness);
  EXPECT_LT(res.stiffness.residual, 0.01);
  for (std::size_t i = 0; i < res.table.omega.size(); ++i)
    EXPECT_NEAR(res.table.added_inertia[i], truth.added(0.0), 0.01 * truth.added(0.0));
  // the decays are fitted with M_hs − ΔK (θ − θ_eq): their constants come back too
  EXPECT_NEAR(res.decay.parameters.added_inertia, truth.decay_added, 0.01 * truth.decay_added);
  EXPECT_NEAR(res.decay.parameters.quadratic_damping, truth.quadratic, 0.01 * truth.quadratic);
  EXPECT_NE(res.provenance.at("added_stiffness").find("ΔK"), std::string::npos);
  const toml::table out = toml::parse(
      device_file_text("[device]\nradius = 0.5\n", res.table, res.provenance, {"test header"}));
  EXPECT_NEAR(out["hydrodynamics"]["added_stiffness"].value_or(0.0), truth.added_stiffness,
              0.01 * truth.added_stiffness);
  // an I_a that varies over the band as much as the spring would is not split silently
  synthetic::Truth varying = truth;
  varying.added_variation = 140.0;
  TempDir dir2("calibrate_added_stiffness_varying");
  synthetic::write_synthetic_calibration(dir2.str(), varying);
  const CalibrationPlan plan2 =
      read_calibration_plan(dir2.file("plan.toml"), {"calibration.added_stiffness=\"forced\""});
  const CalibrationResult res2 =
      calibrate(plan2, obtain_runs(plan2, {}, varying.version, log), body_of(varying), "test");
  const std::string s2 = calibration_summary(res2);
  EXPECT_NE(s2.find("not separable"), std::string::npos) << s2;
  // an unknown source is refused, naming the key
  const std::string bad = message_of([&] {
    read_calibration_plan(dir.file("plan.toml"), {"calibration.added_stiffness=\"static\""});
  });
  EXPECT_NE(bad.find("added_stiffness"), std::string::npos) << bad;
}

TEST(Calibrate, WithoutQuadraticDampingTheTableHoldsTheEquivalentLinearDamping) {
  // calibration.quadratic_damping = "none": B_q = 0 and B(ω) the mean over the amplitudes of
  // B_eq = B + (8/3π) B_q ω θa; no free decay needed
  TempDir dir("calibrate_bq_none");
  synthetic::Truth truth;
  truth.releases = {};
  synthetic::write_synthetic_calibration(dir.str(), truth);
  const CalibrationPlan plan =
      read_calibration_plan(dir.file("plan.toml"), {"calibration.quadratic_damping=\"none\""});
  std::ostringstream log;
  const CalibrationResult res =
      calibrate(plan, obtain_runs(plan, {}, truth.version, log), body_of(truth), "test");
  EXPECT_TRUE(res.problems.empty()) << calibration_summary(res);
  EXPECT_EQ(res.table.quadratic_damping, 0.0);
  for (std::size_t i = 0; i < res.table.omega.size(); ++i) {
    const double w = res.table.omega[i];
    double mean = 0;
    for (double a : truth.amplitudes)
      mean += (truth.damping(w) + 8.0 / (3.0 * synthetic::pi) * truth.quadratic * w * a) /
              static_cast<double>(truth.amplitudes.size());
    EXPECT_NEAR(res.table.radiation_damping[i], mean, 0.01 * mean) << w;
  }
  EXPECT_NE(res.provenance.at("quadratic_damping").find("B_q = 0"), std::string::npos);
}

TEST(Calibrate, QuadraticDampingFromTheForcedRunsNeedsNoFreeDecay) {
  // calibration.quadratic_damping = "forced": B_q pooled over the forced runs' two amplitudes;
  // a plan without free decays is then complete, and the table is the same
  TempDir dir("calibrate_bq_forced");
  synthetic::Truth truth;
  truth.releases = {};
  synthetic::write_synthetic_calibration(dir.str(), truth);
  const std::string no_decay = message_of([&] { read_calibration_plan(dir.file("plan.toml")); });
  EXPECT_NE(no_decay.find("[[free_decay]]"), std::string::npos) << no_decay;
  const CalibrationPlan plan =
      read_calibration_plan(dir.file("plan.toml"), {"calibration.quadratic_damping=\"forced\""});
  EXPECT_EQ(plan.quadratic_damping, QuadraticDampingSource::forced);
  std::ostringstream log;
  const CalibrationResult res =
      calibrate(plan, obtain_runs(plan, {}, truth.version, log), body_of(truth), "test");
  EXPECT_TRUE(res.problems.empty()) << calibration_summary(res);
  EXPECT_TRUE(res.decay_runs.empty());
  EXPECT_NEAR(res.table.quadratic_damping, truth.quadratic, 0.01 * truth.quadratic);
  for (std::size_t i = 0; i < res.table.omega.size(); ++i) {
    const double w = res.table.omega[i];
    EXPECT_NEAR(res.table.radiation_damping[i], truth.damping(w), 0.01 * truth.damping(w)) << w;
    EXPECT_NEAR(res.table.added_inertia[i], truth.added(w), 0.01 * truth.added(w)) << w;
  }
  EXPECT_NE(res.provenance.at("quadratic_damping").find("no free decays"), std::string::npos);
  EXPECT_EQ(res.provenance.count("equilibrium_offset"), 0u);
  EXPECT_NE(calibration_summary(res).find("pooled over the forced runs"), std::string::npos);
  // an unknown source is refused, naming the key
  const std::string bad = message_of([&] {
    read_calibration_plan(dir.file("plan.toml"), {"calibration.quadratic_damping=\"guess\""});
  });
  EXPECT_NE(bad.find("quadratic_damping"), std::string::npos) << bad;
}

TEST(CalibrationPlan, BadPlansGetClearErrors) {
  TempDir dir("calibrate_plan");
  const synthetic::Truth truth;
  synthetic::write_synthetic_calibration(dir.str(), truth, false);
  const std::string plan = dir.file("plan.toml");
  EXPECT_NO_THROW(read_calibration_plan(plan));
  using wec::input::InputError;
  // a missing case file, named with its location in the plan
  std::filesystem::remove(dir.file("scenes/forced_T190_a120.toml"));
  const std::string missing = message_of([&] { read_calibration_plan(plan); });
  EXPECT_NE(missing.find("plan.toml:"), std::string::npos) << missing;
  EXPECT_NE(missing.find("forced_T190_a120.toml' does not exist"), std::string::npos) << missing;
  synthetic::write_file(dir.file("scenes/forced_T190_a120.toml"), "x = 1\n");
  // too few runs, unknown keys, unknown incident run, periods that differ
  EXPECT_NE(message_of([&] { read_calibration_plan(plan, {"sph.dp=-1"}); }).find("sph.dp"),
            std::string::npos);
  EXPECT_THROW(read_calibration_plan(plan, {"sph.colour=\"red\""}), InputError);
  {
    std::ifstream in(plan);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string good = text;
    const std::string key = "incident = \"empty_fixed_T250\"";
    text.replace(text.find(key), key.size(), "incident = \"nope\"");
    synthetic::write_file(plan, text);
    const std::string incident = message_of([&] { read_calibration_plan(plan); });
    EXPECT_NE(incident.find("incident 'nope' is not an [[empty_tank]] run"), std::string::npos)
        << incident;
    synthetic::write_file(plan, good);
  }
  std::ofstream(plan, std::ios::app) << "[[forced]]\nname = \"extra\"\nscene = "
                                        "\"scenes/forced_T190_a120.toml\"\nperiod = 9.0\n";
  const std::string periods = message_of([&] { read_calibration_plan(plan); });
  EXPECT_NE(periods.find("must be the same set"), std::string::npos) << periods;
  // located at the run that breaks it (plan-wide conditions name a key too: tests/data/fuzz/plan)
  EXPECT_NE(periods.find("plan.toml:"), std::string::npos) << periods;
  EXPECT_NE(periods.find("].period': forced-oscillation periods"), std::string::npos) << periods;
}

TEST(CalibrationPlan, TooFewRunsNeedAllowIncomplete) {
  TempDir dir("calibrate_few");
  synthetic::Truth truth;
  truth.periods = {1.5, 2.5};
  truth.releases = {0.1};
  synthetic::write_synthetic_calibration(dir.str(), truth, false);
  const std::string few = message_of([&] { read_calibration_plan(dir.file("plan.toml")); });
  EXPECT_NE(few.find("allow_incomplete"), std::string::npos) << few;
  EXPECT_NO_THROW(
      read_calibration_plan(dir.file("plan.toml"), {"calibration.allow_incomplete=true"}));
}

// One forced amplitude per period is enough unless B_q comes from the forced runs (which need two
// amplitudes to separate it from B): a reduced plan of one amplitude with quadratic_damping =
// "none" is read, and calibrates B(ω) as the B_eq of that amplitude.
TEST(CalibrationPlan, OneForcedAmplitudeIsEnoughUnlessBqComesFromTheForcedRuns) {
  TempDir dir("calibrate_one_amplitude");
  synthetic::Truth truth;
  truth.periods = {1.5, 2.5};
  truth.amplitudes = {0.1};
  truth.releases = {0.1};
  synthetic::write_synthetic_calibration(dir.str(), truth, false);
  const std::string plan = dir.file("plan.toml");
  const std::string forced = message_of([&] {
    read_calibration_plan(
        plan, {"calibration.allow_incomplete=true", "calibration.quadratic_damping=\"forced\""});
  });
  EXPECT_NE(forced.find("needs two amplitudes"), std::string::npos) << forced;
  const CalibrationPlan p = read_calibration_plan(
      plan, {"calibration.allow_incomplete=true", "calibration.quadratic_damping=\"none\""});
  EXPECT_EQ(p.of_kind(RunKind::forced).size(), 2u);
}

// A finished run whose scene text and version match is not reused when today's code builds
// that scene into a different number of particles (a changed particle generator).
TEST(Calibrate, ARunOfASceneTheCodeNowBuildsDifferentlyIsNotReused) {
  TempDir dir("calibrate_particles");
  const std::string scene = dir.file("still.toml");
  const std::string text =
      "[domain]\ndim = 2\ndp = 0.05\n[tank]\nlower = [0.0, 0.0]\nupper = [0.6, 0.45]\n"
      "[fluid]\n[[fluid.blocks]]\nlower = [0.0, 0.0]\nupper = [0.6, 0.3]\n[time]\nend = 0.1\n";
  synthetic::write_file(scene, text);
  const std::size_t built = wec::sph::load_scene(scene).simulation->particles().size();
  ASSERT_GT(built, 50u);
  auto write_run = [&](const std::string& name, std::size_t n) {
    auto w = wec::sph::io::RunWriter::create(
        dir.file(name), {text, "0.1.0 (x)", 2, 0.05, 0.1, 20, 1000}, {{"p", "Pa"}});
    const std::vector<double> row{0.0};
    w.append(0.0, row);
    w.append(0.1, row);
    const std::vector<double> xy(2 * n, 0.0), one(n, 1000.0);
    const std::vector<int> kind(n, 0);
    w.write_snapshot({0.0, 2, n, xy.data(), xy.data(), one.data(), one.data(), kind.data()});
    w.set_attribute("wall_seconds", 1.0);
    w.set_attribute("end_time", 0.1);
    w.flush();
  };
  write_run("same", built);
  write_run("other", built + 1);
  EXPECT_EQ(read_run_record(dir.file("other")).initial_particles, built + 1);
  std::ostringstream log;
  bool reused = false;
  EXPECT_NO_THROW(
      obtain_run("same", scene, dir.file("same"), 0.05, false, {}, "0.1.0 (y)", log, &reused));
  EXPECT_TRUE(reused);
  const std::string why = message_of(
      [&] { obtain_run("other", scene, dir.file("other"), 0.05, false, {}, "0.1.0 (y)", log); });
  EXPECT_NE(why.find("particle generation changed"), std::string::npos) << why;
  EXPECT_NE(why.find(std::to_string(built)), std::string::npos) << why;
}
