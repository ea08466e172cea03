// The end stops of the SPH hinge and of the ROM are one law (common/pto/end_stop.hpp): the same
// stop parameters give the same impact in both solvers. An arm of inertia I (no fluid, no
// gravity) turning at ω0 onto the upper stop, with a rotary PTO damper, integrated by the SPH
// hinge's predictor-corrector at an SPH time step and by the ROM's CVODE with the ROM's Pto:
// the angle histories, the deepest penetration and the rate the arm leaves the stop with agree.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "common/geometry/device_geometry.hpp"
#include "rom/cvode_integrator.hpp"
#include "rom/pto.hpp"
#include "sph/bodies/hinge_motion.hpp"
#include "tests/sph/bodies/synthetic_load.hpp"

namespace {

constexpr double kInertia = 600.0, kPtoDamping = 200.0, kOmega0 = 1.5, kStop = 0.1;
constexpr double kStiffness = 2e5, kDt = 1e-4, kEnd = 0.5;

struct Impact {
  std::vector<double> theta;                            // at every kDt
  double deepest = 0.0, rate_in = 0.0, rate_out = 0.0;  // rates as the arm passes θmax
};

void summarise(Impact& r, const std::vector<double>& omega) {
  r.deepest = *std::max_element(r.theta.begin(), r.theta.end()) - kStop;
  for (std::size_t i = 1; i < r.theta.size(); ++i) {
    if (r.theta[i - 1] <= kStop && r.theta[i] > kStop && r.rate_in == 0.0) r.rate_in = omega[i - 1];
    if (r.theta[i - 1] > kStop && r.theta[i] <= kStop) {
      r.rate_out = omega[i];
      break;
    }
  }
}

Impact sph_impact(double stop_damping) {
  using namespace wec::sph;
  HingeSpec s;
  s.mass.mass = 1.0;
  s.mass.cog = Eigen::Vector3d(1.0, 0, 0);
  s.mass.inertia = Eigen::Matrix3d::Identity() * (kInertia - 1.0);  // I about the axis
  s.gravity.setZero();
  s.omega0 = kOmega0;
  s.pto.kind = PtoSpec::Kind::Rotary;
  s.pto.damping = kPtoDamping;
  s.pto.end_stops = wec::pto::EndStops{{-1.0, kStop}, kStiffness, stop_damping};
  HingeMotion h(s);
  Impact r;
  std::vector<double> omega;
  r.theta.push_back(h.theta());
  omega.push_back(h.omega());
  wec::sph::testing::drive(h, wec::sph::testing::no_load, 0.0, kDt,
                           static_cast<int>(std::lround(kEnd / kDt)), [&](double) {
                             r.theta.push_back(h.theta());
                             omega.push_back(h.omega());
                           });
  summarise(r, omega);
  return r;
}

// I θ'' = −C θ' + M_stop(θ, θ') with the ROM's Pto, by the ROM's integrator
class ArmOnStops : public wec::rom::OdeSystem {
 public:
  ArmOnStops(const wec::rom::Pto& pto, double C) : pto_(pto), C_(C) {}
  std::size_t size() const override { return 2; }
  bool rhs(double, const double* y, double* dydt) const override {
    dydt[0] = y[1];
    dydt[1] =
        (-pto_.rotational_damping(y[0], C_) * y[1] + pto_.end_stop_moment(y[0], y[1])) / kInertia;
    return true;
  }

 private:
  const wec::rom::Pto& pto_;
  double C_;
};

Impact rom_impact(double stop_damping, double pto_damping = kPtoDamping) {
  using namespace wec::rom;
  PtoSpec spec;
  spec.kind = PtoKind::Rotary;
  spec.end_stops = std::array<double, 2>{-1.0, kStop};
  spec.end_stop_stiffness = kStiffness;
  spec.end_stop_damping = stop_damping;
  const Pto pto(spec, wec::geometry::DeviceGeometry::wavestar_1to10(), 0.0, false, 1.0);
  ArmOnStops arm(pto, pto_damping);
  Tolerances tol;
  tol.rtol = 1e-9;
  tol.atol = 1e-12;
  tol.max_step = kDt;
  CvodeIntegrator cv(arm, tol);
  const double y0[2] = {0.0, kOmega0};
  cv.start(0.0, y0);
  Impact r;
  std::vector<double> omega;
  const auto n = std::lround(kEnd / kDt);
  for (long i = 0; i <= n; ++i) {
    if (i > 0) cv.advance(static_cast<double>(i) * kDt);
    r.theta.push_back(cv.state()[0]);
    omega.push_back(cv.state()[1]);
  }
  summarise(r, omega);
  return r;
}

}  // namespace

TEST(EndStopEquivalence, SameStopGivesTheSameImpactInSphAndRom) {
  const double critical = 2.0 * std::sqrt(kStiffness * kInertia);
  for (double c : {0.0, 0.3 * critical, critical}) {
    const Impact sph = sph_impact(c), rom = rom_impact(c);
    ASSERT_EQ(sph.theta.size(), rom.theta.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < sph.theta.size(); ++i)
      worst = std::max(worst, std::abs(sph.theta[i] - rom.theta[i]));
    std::printf(
        "stop damping %.0f N m s/rad: deepest %.6f (SPH) %.6f (ROM) rad, leaves at %.5f / %.5f "
        "rad/s, worst |dtheta| %.2e rad\n",
        c, sph.deepest, rom.deepest, sph.rate_out, rom.rate_out, worst);
    ASSERT_GT(sph.deepest, 0.0);  // both reached the stop and left it
    ASSERT_LT(sph.rate_out, 0.0);
    ASSERT_LT(rom.rate_out, 0.0);
    EXPECT_NEAR(sph.deepest, rom.deepest, 0.005 * rom.deepest);
    EXPECT_NEAR(sph.rate_out, rom.rate_out, 0.005 * std::abs(rom.rate_out));
    EXPECT_LT(worst, 0.005 * rom.deepest + 1e-6);
  }
  // without the PTO damper the critical stop returns the arm at e^-2 of its impact rate and the
  // elastic one at the full rate (common/pto/end_stop.hpp); with it the elastic one loses the
  // damper's decay over the half period on the stop, exp(-C/(2I) pi sqrt(I/k))
  const Impact critical_stop = rom_impact(critical, 0.0), elastic = rom_impact(0.0, 0.0),
               damped = rom_impact(0.0);
  const double pto_decay = std::exp(-kPtoDamping / (2.0 * kInertia) * std::numbers::pi *
                                    std::sqrt(kInertia / kStiffness));
  const auto rebound = [](const Impact& i) { return -i.rate_out / i.rate_in; };
  std::printf(
      "rebound/impact rate: critical %.4f (e^-2 = %.4f), elastic %.5f, with the PTO %.4f "
      "(%.4f)\n",
      rebound(critical_stop), std::exp(-2.0), rebound(elastic), rebound(damped), pto_decay);
  EXPECT_NEAR(rebound(critical_stop), std::exp(-2.0), 0.01 * std::exp(-2.0));
  EXPECT_NEAR(rebound(elastic), 1.0, 1e-3);
  EXPECT_NEAR(rebound(damped), pto_decay, 0.002);
}
