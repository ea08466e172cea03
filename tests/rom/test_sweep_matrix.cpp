// Sweeps and the power matrix: consistent with single evaluations, Froude scaling behaves, the
// annual energy is the hour-weighted sum.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "rom/linear_theory.hpp"
#include "rom/power_matrix.hpp"
#include "rom/sweep.hpp"
#include "tests/rom/synthetic_device.hpp"

namespace wec::rom {
namespace {

TEST(Sweep, OverCMatchesSingleEvaluations) {
  const Device d = testing::synthetic_device();
  SweepOptions o;
  o.variable = SweepVariable::C;
  const RegularPowerProblem p(d, Fidelity::parse("linear"), o.H, o.T);
  const double c = linear_optimal_damping(p.linear());
  o.values = {0.1 * c, c, 10 * c};
  const auto pts = sweep(d, Fidelity::parse("linear"), o);
  ASSERT_EQ(pts.size(), 3u);
  for (const auto& pt : pts) {
    EXPECT_TRUE(pt.error.empty()) << pt.error;
    EXPECT_NEAR(pt.P, p.power(pt.value), 1e-9 * pt.P);
    EXPECT_GT(pt.P, 0);
  }
  EXPECT_GT(pts[1].P, pts[0].P);
  EXPECT_GT(pts[1].P, pts[2].P);
}

TEST(Sweep, OverTOptimisesEachPointAndReportsRefusals) {
  const Device d = testing::synthetic_device();
  SweepOptions o;
  o.variable = SweepVariable::T;
  o.values = {1.0, 2.8};  // 1 s: H = 0.25 m is past breaking in 3 m of water
  const auto pts = sweep(d, Fidelity::parse("linear"), o);
  EXPECT_FALSE(pts[0].error.empty());
  EXPECT_TRUE(std::isnan(pts[0].P));
  EXPECT_TRUE(pts[1].error.empty());
  EXPECT_NEAR(pts[1].C / pts[1].linear_C_opt, 1.0, 0.01);
}

TEST(Sweep, FroudeScaledDeviceInFroudeScaledWaveScalesPower) {
  // the linear model in a Froude-scaled wave: P ∝ s^3.5, C_rot ∝ s^4.5, CWR unchanged
  const Device d = testing::synthetic_device();
  SweepOptions o;
  o.variable = SweepVariable::D;
  o.values = {1.0, 5.0};
  o.scale_wave = true;
  o.H = 0.1;
  const auto pts = sweep(d, Fidelity::parse("linear"), o);
  ASSERT_TRUE(pts[1].error.empty()) << pts[1].error;
  EXPECT_NEAR(pts[1].P / pts[0].P, std::pow(5.0, 3.5), 0.01 * std::pow(5.0, 3.5));
  EXPECT_NEAR(pts[1].C_rotational / pts[0].C_rotational, std::pow(5.0, 4.5),
              0.02 * std::pow(5.0, 4.5));
  EXPECT_NEAR(pts[1].cwr_deep, pts[0].cwr_deep, 0.01 * pts[0].cwr_deep);
  EXPECT_NEAR(pts[1].T, 0.0 + 2.8 * std::sqrt(5.0), 1e-12);
}

TEST(PowerMatrix, CellsMatchSingleRunsAndPowerGrowsAsHsSquared) {
  const Device d = testing::synthetic_device();
  PowerMatrixOptions o;
  o.Hs = {0.05, 0.1};
  o.Tp = {2.0, 3.0};
  o.irregular.record_periods = 40;
  const Fidelity lin = Fidelity::parse("linear");
  const PowerMatrix m = power_matrix(d, lin, o);
  for (std::size_t i = 0; i < 2; ++i)
    for (std::size_t j = 0; j < 2; ++j) {
      EXPECT_TRUE(m.note[i * 2 + j].empty()) << m.note[i * 2 + j];
      const IrregularPowerProblem p(d, lin, o.Hs[i], o.Tp[j], o.irregular);
      EXPECT_NEAR(m.at(i, j), p.power(linear_optimal_damping(p.linear())), 1e-9 * m.at(i, j));
    }
  // linear model, same seed and C: P ∝ Hs²
  EXPECT_NEAR(m.at(1, 0) / m.at(0, 0), 4.0, 1e-3);
  EXPECT_EQ(m.evaluations, 4);
}

TEST(PowerMatrix, AnnualEnergyIsTheHourWeightedSum) {
  PowerMatrix m;
  m.Hs = {1, 2};
  m.Tp = {5, 7};
  m.P = {10, 20, 30, 40};
  m.note.assign(4, "");
  const AnnualEnergy a = annual_energy(m, {{1, 5, 100}, {2, 7, 50}, {1.5, 6, 10}});
  EXPECT_NEAR(a.energy_J, (10 * 100 + 40 * 50 + 25 * 10) * 3600.0, 1e-6);
  EXPECT_DOUBLE_EQ(a.hours, 160);
  EXPECT_THROW(annual_energy(m, {{3, 5, 1}}), input::InputError);
  m.P[3] = std::nan("");
  EXPECT_THROW(annual_energy(m, {{2, 7, 1}}), input::InputError);
  EXPECT_NO_THROW(annual_energy(m, {{2, 7, 0}}));  // no hours there: not needed
}

TEST(PowerMatrix, ScatterTableErrorsNameTheLine) {
  const auto f = std::filesystem::temp_directory_path() / "wecsph_scatter_test.csv";
  std::ofstream(f) << "# test\nHs,Tp,hours\n1.0,5.0,100\n1.0,-5.0,3\n";
  try {
    read_scatter_table(f.string());
    ADD_FAILURE() << "no error";
  } catch (const input::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(":4:"), std::string::npos) << e.what();
  }
  std::ofstream(f) << "Hs,Tp,hours\n1.0,5.0,100\n2.0,7.0,3\n";
  EXPECT_EQ(read_scatter_table(f.string()).size(), 2u);
  std::filesystem::remove(f);
}

}  // namespace
}  // namespace wec::rom
