#include "rom/hydrostatics.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

using wec::geometry::DeviceGeometry;
using wec::geometry::FloatShape;
using wec::rom::Hydrostatics;
using wec::rom::Submerged;

namespace {
constexpr double pi = std::numbers::pi;
constexpr double rho = 1000.0, g = 9.81;

DeviceGeometry section_2d() {
  DeviceGeometry d = DeviceGeometry::wavestar_1to10();
  d.shape = FloatShape::CylinderSection2D;
  d.mass = 335.0;
  d.inertia_cog = 190.0;
  return d;
}

// Exact volume and centroid of the whole float (hemisphere + cylinder, or half-disc + rectangle).
Submerged whole_float(const DeviceGeometry& d, double theta) {
  const double R = d.radius, Hc = d.cylinder_height;
  double v1, z1, v2;
  if (d.is_2d()) {
    v1 = 0.5 * pi * R * R, z1 = -4.0 * R / (3.0 * pi), v2 = 2.0 * R * Hc;
  } else {
    v1 = 2.0 / 3.0 * pi * R * R * R, z1 = -3.0 * R / 8.0, v2 = pi * R * R * Hc;
  }
  Submerged s;
  s.volume = v1 + v2;
  const double s_axis = (v1 * z1 + v2 * 0.5 * Hc) / s.volume;
  s.centroid = d.rotate(d.sphere_centre, theta) + s_axis * d.float_axis(theta);
  return s;
}
}  // namespace

TEST(Hydrostatics, CapClosedFormsAtTheirLimits) {
  const double R = 0.5;
  EXPECT_NEAR(wec::rom::cap_volume(R, 0.0), 2.0 / 3.0 * pi * R * R * R, 1e-15);
  EXPECT_NEAR(wec::rom::cap_volume(R, -R), 4.0 / 3.0 * pi * R * R * R, 1e-15);
  EXPECT_EQ(wec::rom::cap_volume(R, R), 0.0);
  EXPECT_NEAR(wec::rom::cap_centroid_depth(R, 0.0), 3.0 * R / 8.0, 1e-15);
  EXPECT_NEAR(wec::rom::cap_centroid_depth(R, -R), 0.0, 1e-15);
  EXPECT_NEAR(wec::rom::segment_area(R, 0.0), 0.5 * pi * R * R, 1e-15);
  EXPECT_NEAR(wec::rom::segment_centroid_depth(R, 0.0), 4.0 * R / (3.0 * pi), 1e-15);
  // Draught 0.4 m of the 1:10 float: V = π 0.4² (1.5 − 0.4)/3.
  EXPECT_NEAR(wec::rom::cap_volume(R, 0.1), pi * 0.16 * 1.1 / 3.0, 1e-15);
}

// The slice integral (used for every pose the cap formula cannot do) against the closed-form cap
// and segment wherever both apply: 1e-12 relative.
TEST(Hydrostatics, SliceIntegralMatchesClosedFormCap) {
  for (const DeviceGeometry& d : {DeviceGeometry::wavestar_1to10(), section_2d()}) {
    int checked = 0;
    for (double theta : {-0.08, -0.03, 0.0, 0.02, 0.1, 0.25})
      for (double eta : {-0.35, -0.2, -0.05, 0.0, 0.04}) {
        Submerged cap;
        if (!wec::rom::submerged_by_cap(d, theta, eta, cap)) continue;
        const Submerged sl = wec::rom::submerged_by_slices(d, theta, eta);
        if (cap.volume == 0.0) {  // dry
          EXPECT_EQ(sl.volume, 0.0);
          continue;
        }
        ++checked;
        EXPECT_NEAR(sl.volume / cap.volume, 1.0, 1e-12) << "theta " << theta << " eta " << eta;
        EXPECT_LT((sl.centroid - cap.centroid).norm(), 1e-12 * d.radius)
            << "theta " << theta << " eta " << eta;
      }
    EXPECT_GE(checked, 15);
  }
}

TEST(Hydrostatics, UprightFloatCutAcrossTheCylinder) {
  // θ = 0, water above the sphere centre: hemisphere + a cylinder of height η − z_c.
  const DeviceGeometry d = DeviceGeometry::wavestar_1to10();
  const Hydrostatics hs(d, rho, g);
  const double R = d.radius, zc = d.sphere_centre.z(), eta = 0.25;
  const double v1 = 2.0 / 3.0 * pi * R * R * R, v2 = pi * R * R * (eta - zc);
  const Submerged s = hs.submerged(0.0, eta);
  EXPECT_NEAR(s.volume / (v1 + v2), 1.0, 1e-12);
  const double zbar = zc + (v1 * (-3.0 * R / 8.0) + v2 * 0.5 * (eta - zc)) / (v1 + v2);
  EXPECT_NEAR(s.centroid.z(), zbar, 1e-12);
  EXPECT_NEAR(s.centroid.x(), d.sphere_centre.x(), 1e-12);
}

TEST(Hydrostatics, FullyDryIsPureWeightAndFullySubmergedIsWholeVolume) {
  for (const DeviceGeometry& d : {DeviceGeometry::wavestar_1to10(), section_2d()}) {
    const Hydrostatics hs(d, rho, g);
    for (double theta : {-0.4, 0.0, 0.3, 0.6}) {
      // Dry: the plane 3 m below everything.
      EXPECT_EQ(hs.submerged(theta, -3.0).volume, 0.0);
      EXPECT_DOUBLE_EQ(hs.moment(theta, -3.0), hs.gravity_moment(theta));
      const Eigen::Vector3d cog = d.rotate(d.cog, theta);
      EXPECT_NEAR(hs.gravity_moment(theta), -d.mass * g * (cog.x() - d.hinge.x()), 1e-9);
      // Submerged: the plane 3 m above everything.
      const Submerged s = hs.submerged(theta, 3.0);
      const Submerged w = whole_float(d, theta);
      EXPECT_NEAR(s.volume / w.volume, 1.0, 1e-12);
      EXPECT_LT((s.centroid - w.centroid).norm(), 1e-12);
      EXPECT_NEAR(hs.buoyancy_moment(theta, 3.0),
                  rho * g * w.volume * (w.centroid.x() - d.hinge.x()), 1e-8);
    }
  }
}

TEST(Hydrostatics, MomentIsContinuousWhereTheCapFormulaStops) {
  // At θ < 0 the float sinks and tilts; somewhere the rim gets wet and the slice integral takes
  // over. Find that angle and check M has no jump there.
  const DeviceGeometry d = DeviceGeometry::wavestar_1to10();
  const Hydrostatics hs(d, rho, g);
  double lo = -0.3, hi = 0.0;  // cap invalid at lo, valid at hi
  Submerged tmp;
  ASSERT_FALSE(wec::rom::submerged_by_cap(d, lo, 0.0, tmp));
  ASSERT_TRUE(wec::rom::submerged_by_cap(d, hi, 0.0, tmp));
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (wec::rom::submerged_by_cap(d, mid, 0.0, tmp) ? hi : lo) = mid;
  }
  const double jump = hs.moment(hi) - hs.moment(lo);
  EXPECT_LT(std::abs(jump), 1e-9 * std::abs(hs.moment(hi)) + 1e-9);
}

TEST(Hydrostatics, EquilibriumOfTheOneToTenFloatIsNearItsReferencePose) {
  const DeviceGeometry d = DeviceGeometry::wavestar_1to10();
  const Hydrostatics hs(d, rho, g);
  const double theta = hs.equilibrium_angle();
  EXPECT_NEAR(hs.moment(theta), 0.0, 1e-8);
  EXPECT_GT(hs.stiffness(theta), 0.0);
  const double lift = d.rotate(d.sphere_centre, theta).z() - d.sphere_centre.z();
  std::printf(
      "1:10 float: M(0) = %.2f N·m, equilibrium θ = %.4f° (sphere centre moves %.2f mm "
      "vertically), K = %.0f N·m/rad\n",
      hs.moment(0.0), theta * 180.0 / pi, lift * 1e3, hs.stiffness(theta));
  EXPECT_LT(std::abs(theta) * 180.0 / pi, 3.0);
}

TEST(Hydrostatics, SmallAngleStiffnessMatchesTheWaterPlaneEstimate) {
  // While the water plane cuts only the sphere, the cap hangs vertically below the sphere centre,
  // so its centroid swings horizontally with the centre: dx/dθ = −(z − z_h) for both it and the
  // CoG. With V' = −A_wp l_x (l_x the centre's lever),
  //   K = −dM/dθ = ρ g A_wp l_x² + ρ g V (z_c − z_h) − m g (z_cog − z_h).
  const DeviceGeometry d = DeviceGeometry::wavestar_1to10();
  const Hydrostatics hs(d, rho, g);
  const double R = d.radius, dc = d.sphere_centre.z();
  const double awp = pi * (R * R - dc * dc);
  const double lx = d.sphere_centre.x() - d.hinge.x();
  const double V = wec::rom::cap_volume(R, dc);
  const double K = rho * g * awp * lx * lx + rho * g * V * (d.sphere_centre.z() - d.hinge.z()) -
                   d.mass * g * (d.cog.z() - d.hinge.z());
  EXPECT_NEAR(hs.stiffness(0.0) / K, 1.0, 1e-6);
}

TEST(Hydrostatics, RejectsBadInput) {
  DeviceGeometry d = DeviceGeometry::wavestar_1to10();
  EXPECT_THROW(Hydrostatics(d, -1.0, g), wec::rom::HydrostaticsError);
  EXPECT_THROW(Hydrostatics(d, rho, 0.0), wec::rom::HydrostaticsError);
  d.mass = -1.0;
  EXPECT_THROW(Hydrostatics(d, rho, g), wec::rom::HydrostaticsError);
}

TEST(Hydrostatics, TwoDClosedFormAgreesWithTheQuadratureEverywhere) {
  // Two independent evaluations of the same exact integral: closed-form antiderivatives and
  // tanh-sinh quadrature, over poses from fully dry to fully submerged, tilts up to ±60°.
  const DeviceGeometry d = section_2d();
  int wet_and_cut = 0;
  for (double slope : {0.0, -0.3, 0.2})
    for (double theta = -1.0; theta <= 1.0; theta += 0.05)
      for (double eta = -1.5; eta <= 1.5; eta += 0.1) {
        const Submerged a = wec::rom::submerged_section_closed_form(d, theta, eta, slope);
        const Submerged b = wec::rom::submerged_by_slices(d, theta, eta, slope);
        ASSERT_NEAR(a.volume, b.volume, 1e-13) << theta << " " << eta << " " << slope;
        if (a.volume > 1e-9) {
          // compare first moments: a nearly dry float's centroid is ill-conditioned, its moment not
          EXPECT_LT((a.centroid - b.centroid).norm() * a.volume, 1e-14)
              << theta << " " << eta << " " << slope;
          if (a.volume < 0.99 * d.float_volume()) ++wet_and_cut;
        }
      }
  EXPECT_GT(wet_and_cut, 300);
}

TEST(Hydrostatics, FroudeScaledDevicesFloatAtTheSameAngle) {
  const DeviceGeometry d = DeviceGeometry::wavestar_1to10();
  const double theta = Hydrostatics(d, rho, g).equilibrium_angle();
  for (double s : {5.0, 10.0}) {
    const Hydrostatics hs(d.scaled(s), rho, g);
    EXPECT_NEAR(hs.equilibrium_angle(), theta, 1e-9) << "D = " << s;
    // moments scale as s^4, stiffness too
    EXPECT_NEAR(hs.stiffness(theta) / Hydrostatics(d, rho, g).stiffness(theta), std::pow(s, 4),
                1e-5 * std::pow(s, 4));
  }
}

TEST(Hydrostatics, MirroredDeviceBehavesTheSame) {
  // The same device facing the other way (float up-wave of the hinge): θ > 0 still lifts the
  // float, so moments, equilibrium and PTO lever are unchanged.
  const DeviceGeometry d = DeviceGeometry::wavestar_1to10();
  DeviceGeometry m = d;
  auto mirror = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3d(2.0 * d.sphere_centre.x() - p.x(), p.y(), p.z());
  };
  m.hinge = mirror(d.hinge), m.cog = mirror(d.cog);
  m.pto_fixed = mirror(d.pto_fixed), m.pto_arm = mirror(d.pto_arm);
  ASSERT_EQ(m.lift_sign(), -1.0);
  const Hydrostatics a(d, rho, g), b(m, rho, g);
  for (double theta : {-0.3, -0.05, 0.0, 0.1, 0.3})
    for (double eta : {-0.1, 0.0, 0.2}) {
      EXPECT_NEAR(a.moment(theta, eta), b.moment(theta, eta), 1e-9) << theta << " " << eta;
      // a slope seen from the mirrored device is the opposite slope
      EXPECT_NEAR(a.moment(theta, eta, 0.1), b.moment(theta, eta, -0.1), 1e-9) << theta;
    }
  EXPECT_NEAR(a.equilibrium_angle(), b.equilibrium_angle(), 1e-12);
  EXPECT_NEAR(d.pto_lever(0.2), m.pto_lever(0.2), 1e-12);
}
