#include "common/waves/wave_theory.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace wv = wec::waves;

namespace {
constexpr double pi = std::numbers::pi;

struct TableRow {
  double h, T, H, k, L, kh, c, cg, m1, S0, X2, a2;
};

// Rows of data/validation/waves_wavemaker_theory_table.csv (comment lines start with '#').
std::vector<TableRow> theory_table() {
  std::ifstream in(std::string(WECSPH_SOURCE_DIR) +
                   "/data/validation/waves_wavemaker_theory_table.csv");
  EXPECT_TRUE(in.good());
  std::vector<TableRow> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::stringstream ss(line);
    std::vector<double> v;
    std::string cell;
    while (std::getline(ss, cell, ',') && v.size() < 14) v.push_back(std::stod(cell));
    // h,T,H,k,L,kh,c,cg,m1,S0,X2,X2/(S0/2),a2,...
    rows.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[12]});
  }
  return rows;
}

void expect_rel(double got, double want, double tol, const std::string& what) {
  EXPECT_NEAR(got, want, tol * std::abs(want) + 1e-12) << what;
}
}  // namespace

TEST(WaveTheory, DispersionSolvesTheRelation) {
  for (double depth : {0.1, 0.5, 3.0, 15.0, 1e4})
    for (double T : {0.5, 1.0, 2.8, 10.0, 30.0}) {
      const double w = 2 * pi / T;
      const double k = wv::wavenumber(w, depth);
      EXPECT_NEAR(9.81 * k * std::tanh(k * depth) / (w * w), 1.0, 1e-13);
    }
  EXPECT_DOUBLE_EQ(wv::wavenumber(2.0, wv::deep_water), 4.0 / 9.81);
  EXPECT_THROW(wv::wavenumber(-1.0, 3.0), wv::WaveError);
}

TEST(WaveTheory, AgreesWithTheWavemakerTheoryTable) {
  const auto rows = theory_table();
  ASSERT_GE(rows.size(), 20u);
  for (const auto& r : rows) {
    const wv::RegularWave w{r.H, r.T, r.h};
    const std::string at =
        "h=" + std::to_string(r.h) + " T=" + std::to_string(r.T) + " H=" + std::to_string(r.H);
    // the CSV is printed with 5 significant digits
    expect_rel(w.k(), r.k, 1e-4, "k " + at);
    expect_rel(w.wavelength(), r.L, 1e-4, "L " + at);
    expect_rel(w.celerity(), r.c, 1e-4, "c " + at);
    expect_rel(w.group_velocity(), r.cg, 1e-4, "cg " + at);
    expect_rel(wv::piston_transfer(w.k() * r.h), r.m1, 1e-4, "m1 " + at);
    expect_rel(wv::piston_stroke(r.H, r.T, r.h), r.S0, 1e-4, "S0 " + at);
    expect_rel(wv::piston_second_order_amplitude(r.H, r.T, r.h), r.X2, 1e-3, "X2 " + at);
    expect_rel(wv::stokes2_second_harmonic_amplitude(w), r.a2, 1e-4, "a2 " + at);
  }
}

TEST(WaveTheory, IncidentPowerBothForms) {
  // deep water: ρ g H² c_g / 8 with c_g = g T/(4π) is ρ g² H² T / (32π)
  const double H = 0.25, T = 2.8;
  EXPECT_NEAR(wv::incident_power(H, T, 1e4) / wv::incident_power_deep(H, T), 1.0, 1e-12);
  EXPECT_NEAR(wv::incident_power_deep(H, T), 1000 * 9.81 * 9.81 * H * H * T / (32 * pi), 1e-9);
  // the seed's tank, h = 3 m: finite-depth power differs (T = 2.8 s: kh ≈ 1.67)
  const double p3 = wv::incident_power(H, T, 3.0);
  std::printf("H = 0.25 m, T = 2.8 s: P_deep = %.2f W/m, P(h = 3 m) = %.2f W/m\n",
              wv::incident_power_deep(H, T), p3);
  EXPECT_LT(std::abs(p3 / wv::incident_power_deep(H, T) - 1.0), 0.2);
  EXPECT_NE(p3, wv::incident_power_deep(H, T));
}

TEST(WaveTheory, MicheLimitRefusesBreakingWavesWithAClearMessage) {
  const double Hb = wv::breaking_height(2.0, 3.0);
  const wv::RegularWave w{1.0, 2.0, 3.0};
  EXPECT_NEAR(Hb, 0.142 * w.wavelength() * std::tanh(w.k() * 3.0), 1e-12);
  EXPECT_NO_THROW(wv::check_breaking(0.68, 2.0, 3.0, false));  // the seed's extreme wave
  try {
    wv::check_breaking(1.2 * Hb, 2.0, 3.0, false);
    ADD_FAILURE() << "no WaveError";
  } catch (const wv::WaveError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("Miche"), std::string::npos) << m;
    EXPECT_NE(m.find("allow_breaking"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(wv::check_breaking(1.2 * Hb, 2.0, 3.0, true));
  EXPECT_THROW(wv::check_breaking(-0.1, 2.0, 3.0, true), wv::WaveError);
  // shallow-water limit: 0.142 · 2π · h ≈ 0.89 h
  EXPECT_NEAR(wv::breaking_height(200.0, 1.0) / 1.0, 0.142 * 2 * pi, 1e-3);
}

TEST(WaveTheory, Stokes2ElevationHasTheBoundHarmonic) {
  const wv::RegularWave w{0.25, 2.8, 3.0};
  const double a2 = wv::stokes2_second_harmonic_amplitude(w);
  EXPECT_GT(a2, 0.0);
  // crest higher than trough is deep by 2 a2
  const double crest = wv::stokes2_elevation(w, 0.0, 0.0);
  const double trough = wv::stokes2_elevation(w, 0.0, 0.5 * w.T);
  EXPECT_NEAR(crest + trough, 2.0 * a2, 1e-14);
  EXPECT_NEAR(crest - trough, w.H, 1e-14);
  // deep water: k a² / 2
  const wv::RegularWave d{0.1, 1.0, wv::deep_water};
  EXPECT_NEAR(wv::stokes2_second_harmonic_amplitude(d), 0.5 * d.k() * 0.0025, 1e-15);
}

TEST(WaveTheory, JonswapIntegratesToHsAndPeaksAtTp) {
  for (double gamma : {1.0, 3.3, 7.0}) {
    const double Hs = 2.0, Tp = 8.0, wp = 2 * pi / Tp;
    const wv::JonswapSpectrum spectrum(Hs, Tp, gamma);
    double m0 = 0.0, best = 0.0, wbest = 0.0;
    const double dw = wp * 1e-4;
    for (double w = 0.2 * wp; w < 30 * wp; w += dw) {
      const double s = spectrum.density(w);
      m0 += s * dw;
      if (s > best) best = s, wbest = w;
    }
    // the tail beyond 30 ωp holds 1.25/30⁴ of the variance
    EXPECT_NEAR(4.0 * std::sqrt(m0) / Hs, 1.0, 2e-5) << "gamma " << gamma;
    EXPECT_NEAR(wbest / wp, 1.0, 2e-3) << "gamma " << gamma;
  }
  // Goda's normalisation: at equal Hs the peak is γ (1 − 0.287 ln γ) times the PM peak (≈ 2.17)
  const double wp = 2 * pi / 8.0;
  const double ratio = wv::jonswap_density(wp, 2, 8, 3.3) / wv::jonswap_density(wp, 2, 8, 1.0);
  EXPECT_NEAR(ratio / (3.3 * (1 - 0.287 * std::log(3.3))), 1.0, 0.03);
}

TEST(WaveTheory, IrregularSeaIsSeededAndHasTheTargetHs) {
  const auto a = wv::irregular_sea(0.1, 2.0, 3.3, 3.0, 400, 42u);
  const auto b = wv::irregular_sea(0.1, 2.0, 3.3, 3.0, 400, 42u);
  const auto c = wv::irregular_sea(0.1, 2.0, 3.3, 3.0, 400, 43u);
  ASSERT_EQ(a.size(), 400u);
  double m0 = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].phase, b[i].phase);
    m0 += 0.5 * a[i].amplitude * a[i].amplitude;
    EXPECT_NEAR(9.81 * a[i].k * std::tanh(a[i].k * 3.0), a[i].omega * a[i].omega, 1e-9);
  }
  EXPECT_NE(a[0].phase, c[0].phase);
  // the band [0.5, 4] ωp keeps > 99.5 % of the variance: Hs within 0.3 %
  EXPECT_NEAR(4.0 * std::sqrt(m0) / 0.1, 1.0, 3e-3);
  // a realised record of one repeat period has that variance (orthogonality of the components)
  const double dw = a[1].omega - a[0].omega;
  const double Trep = 2 * pi / dw;
  const int n = 20000;
  double var = 0.0;
  for (int i = 0; i < n; ++i) {
    const double e = wv::elevation(a, 0.0, Trep * i / n);
    var += e * e / n;
  }
  EXPECT_NEAR(var / m0, 1.0, 1e-9);
}
