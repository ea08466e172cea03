// Prescribed forced pitch of the 2D float section in still water (cases/wavestar_forced_2d.toml
// at a CI resolution): the holding moment minus body inertia and gravity is the fluid moment;
// minus the linear hydrostatic moment it is the radiation moment, whose first harmonic must be
// the same in the last two forced periods (the forced-motion data of the calibration).
// CI set-up (documented in docs/VALIDATION.md): dp = 0.1 m, depth 1.5 m instead of 3 m (the
// water is deep for T = 1.5 s: kh = 2.7), theta_a = 0.05 rad, T = 1.5 s, 1 ramp period + 4; the
// last two are compared.
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "common/input/parameter_dictionary.hpp"
#include "tests/sph/scene_run.hpp"

using namespace wec::sph;
namespace st = wec::sph::scenetest;

namespace {

// First-harmonic coefficients (a on sin ωt, b on cos ωt) of v over [t0, t0 + T], trapezoid rule.
std::pair<double, double> first_harmonic(const std::vector<double>& t, const std::vector<double>& v,
                                         double t0, double period) {
  const double w = 2.0 * M_PI / period;
  double a = 0.0, b = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double ta = t[i - 1], tb = t[i];
    if (ta < t0 - 1e-9 || tb > t0 + period + 1e-9) continue;
    const double dt = tb - ta;
    a += 0.5 * dt * (v[i - 1] * std::sin(w * ta) + v[i] * std::sin(w * tb));
    b += 0.5 * dt * (v[i - 1] * std::cos(w * ta) + v[i] * std::cos(w * tb));
  }
  return {2.0 * a / period, 2.0 * b / period};
}
}  // namespace

TEST(ForcedOscillation, RadiationMomentHasAStableFirstHarmonic2D) {
  st::SingleThread one;
  std::string text = st::read_text(st::case_file("wavestar_forced_2d.toml"));
  for (int k = 0; k < 2; ++k) {  // tank and fluid block: 1.5 m deep
    const auto at = text.find("[0.0, -3.0]");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 11, "[0.0, -1.5]");
  }
  const double period = 1.5, theta_a = 0.05, end = 5.0 * period;
  auto d = wec::input::Dictionary::from_string(text, st::case_file("wavestar_forced_2d.toml"));
  d->set("domain.dp=0.1");
  d->set("bodies.float.prescribed.period=1.5");
  d->set("bodies.float.prescribed.ramp_time=1.5");
  d->set("time.end=7.5");
  Scene scene = build_scene(*d);
  double rho_min = 1e9, rho_max = 0.0;
  const auto s = st::run(scene, end, 0.005);
  const auto t = s.time;
  const auto theta = s.column("float.theta"), acc = s.column("float.theta_accel");
  const auto m_fluid = s.column("float.moment_fluid"), m_grav = s.column("float.moment_gravity");
  const auto m_hold = s.column("float.holding_moment");
  for (double r : s.column("density_min")) rho_min = std::min(rho_min, r);
  for (double r : s.column("density_max")) rho_max = std::max(rho_max, r);
  EXPECT_GT(rho_min, 970.0);
  EXPECT_LT(rho_max, 1030.0);

  // the holding moment closes the body's balance about the hinge: I θ'' = M_f + M_g + M_hold
  const double mass = 334.8606793, inertia = 189.1354;
  const double i_axis = inertia + mass * (1.4 * 1.4 + 1.3 * 1.3);
  for (std::size_t i = 0; i < t.size(); ++i)
    ASSERT_NEAR(m_hold[i] - (i_axis * acc[i] - m_grav[i]), -m_fluid[i],
                1e-6 * (1.0 + std::abs(m_fluid[i])));

  // linear hydrostatic (buoyancy) stiffness of the section about the hinge at theta = 0:
  // K_b = ρ g (L_wp dx² + A (z_c − z_h)), water-line length 2 sqrt(R² − d²), d = 0.1 m, the
  // segment area A below the water (the generator's cap_stiffness without the weight term).
  const double rho = 1000.0, g = 9.81, R = 0.5, dz = 0.1, dx = 1.598, zc_zh = 0.1 - 1.694;
  const double area = R * R * std::acos(dz / R) - dz * std::sqrt(R * R - dz * dz);
  const double k_b = rho * g * (2.0 * std::sqrt(R * R - dz * dz) * dx * dx + area * zc_zh);
  std::vector<double> m_rad(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) m_rad[i] = m_fluid[i] + k_b * theta[i];

  const auto [a2, b2] = first_harmonic(t, m_rad, 3.0 * period, period);
  const auto [a3, b3] = first_harmonic(t, m_rad, 4.0 * period, period);
  const double w = 2.0 * M_PI / period;
  const double added = a3 / (w * w * theta_a), damping = -b3 / (w * theta_a);
  RecordProperty("added_inertia_kgm2_per_m", std::to_string(added));
  RecordProperty("damping_Nms_per_m", std::to_string(damping));
  std::printf(
      "forced 2D: last period harmonic a = %.1f b = %.1f N m (the one before: %.1f, %.1f); I_a = "
      "%.0f "
      "kg m2/m, B = %.0f N m s/m\n",
      a3, b3, a2, b2, added, damping);
  const double size = std::hypot(a3, b3);
  // measured at this resolution: 4-7% between successive periods (docs/VALIDATION.md)
  EXPECT_LT(std::hypot(a3 - a2, b3 - b2), 0.10 * size);
  EXPECT_GT(added, 0.0);    // the water adds inertia
  EXPECT_GT(damping, 0.0);  // and radiates energy away
}
