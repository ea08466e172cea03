#include "sph/waves/piston_wavemaker.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "common/waves/piston_transfer.hpp"
#include "common/waves/wave_theory.hpp"

using namespace wec::waves;

namespace {
// The row h, T, H of the wave-maker table (data/validation/): {S0, X2}.
std::pair<double, double> table_row(double h, double T, double H) {
  std::ifstream in(std::string(WECSPH_SOURCE_DIR) +
                   "/data/validation/waves_wavemaker_theory_table.csv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'h') continue;
    std::stringstream ss(line);
    std::vector<double> v;
    std::string cell;
    while (std::getline(ss, cell, ',') && v.size() < 11) v.push_back(std::stod(cell));
    if (std::abs(v[0] - h) < 1e-9 && std::abs(v[1] - T) < 1e-9 && std::abs(v[2] - H) < 1e-9)
      return {v[9], v[10]};
  }
  ADD_FAILURE() << "row not found in the wave-maker table";
  return {0, 0};
}
}  // namespace

TEST(PistonWavemaker, AmplitudesMatchTheSharedTable) {
  for (auto [h, T, H] : {std::tuple{1.0, 2.0, 0.1}, {0.5, 2.5, 0.1}, {1.0, 1.0, 0.05}}) {
    const auto [s0, x2] = table_row(h, T, H);
    PistonWavemakerSpec s{H, T, h};
    const auto law = piston_paddle_law(s);
    ASSERT_EQ(law->terms().size(), 2u);
    EXPECT_NEAR(2 * law->terms()[0].amplitude / s0, 1.0, 1e-3);
    EXPECT_NEAR(law->terms()[1].amplitude / x2, 1.0, 1e-3);
    EXPECT_EQ(law->terms()[1].multiple, 2);
  }
}

TEST(PistonWavemaker, RampThenTheSecondOrderPaddleMotion) {
  PistonWavemakerSpec s{0.25, 2.8, 3.0};
  s.phase = 0.4;
  const auto law = piston_paddle_law(s);
  // starts at rest, at the rest position
  EXPECT_EQ(law->value(0.0), 0.0);
  EXPECT_EQ(law->rate(0.0), 0.0);
  EXPECT_NEAR(law->rate(1e-6), 0.0, 1e-6);
  // after the ramp (2 periods): exactly the transfer-function motion of piston_transfer
  const PistonMotion ref{0.25, 2.8, 3.0, 0.4};
  for (double t = 5.7; t < 12.0; t += 0.37) {
    EXPECT_NEAR(law->value(t), ref.displacement(t), 1e-12);
    EXPECT_NEAR(law->rate(t), ref.velocity(t), 1e-12);
  }
  // during the ramp the amplitude grows monotonically in envelope
  double peak1 = 0, peak2 = 0;
  for (double t = 0; t < 2.8; t += 0.01) peak1 = std::max(peak1, std::abs(law->value(t)));
  for (double t = 2.8; t < 5.6; t += 0.01) peak2 = std::max(peak2, std::abs(law->value(t)));
  EXPECT_LT(peak1, peak2);
  s.second_order = false;
  EXPECT_EQ(piston_paddle_law(s)->terms().size(), 1u);
}

TEST(PistonWavemaker, RefusesBreakingWavesUnlessAllowed) {
  PistonWavemakerSpec s{1.5, 2.0, 3.0};
  EXPECT_THROW(piston_paddle_law(s), WaveError);
  s.allow_breaking = true;
  EXPECT_NO_THROW(piston_paddle_law(s));
  s.ramp_periods = -1;
  EXPECT_THROW(piston_paddle_law(s), WaveError);
  EXPECT_NO_THROW(piston_paddle_law(PistonWavemakerSpec{0.68, 2.0, 3.0}));  // seed's extreme wave
}
