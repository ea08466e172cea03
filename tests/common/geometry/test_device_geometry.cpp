#include "common/geometry/device_geometry.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

using wec::geometry::DeviceGeometry;
using wec::input::Dictionary;
using wec::input::InputError;

namespace {
constexpr double pi = std::numbers::pi;

std::string device_text(const std::string& mass = "220.0") {
  return "[device]\nshape = \"hemisphere-cylinder\"\nradius = 0.5\ncylinder_height = 0.22\n"
         "sphere_centre = [5.0, 0.0, 0.1]\nhinge = [3.402, 0.0, 1.694]\nmass = " +
         mass +
         "\ncog = [4.802, 0.0, 0.394]\ninertia_cog = 124.26\n"
         "pto_fixed = [3.402, 0.0, 2.518]\npto_arm = [3.12, 0.0, 1.976]\n";
}

std::string error_of(const std::string& text) {
  try {
    auto d = Dictionary::from_string(text, "dev.toml");
    DeviceGeometry::from_section(d->root().section("device"));
    d->check_all_used();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(DeviceGeometry, OneToTenFloatMatchesThePaper) {
  const DeviceGeometry g = DeviceGeometry::wavestar_1to10();
  EXPECT_NO_THROW(g.validate());
  EXPECT_NEAR(g.draught(), 0.4, 1e-15);                    // seed §3.1
  EXPECT_NEAR(g.radius + g.cylinder_height, 0.72, 1e-15);  // total height
  const double zc = g.sphere_centre.z();
  EXPECT_NEAR(2.0 * std::sqrt(g.radius * g.radius - zc * zc), 0.98, 0.001);  // water-plane diameter
  EXPECT_NEAR(g.cog.x() - g.hinge.x(), 1.4, 1e-12);
  EXPECT_NEAR(g.cog.z() - g.hinge.z(), -1.3, 1e-12);
  EXPECT_NEAR(g.inertia_about_hinge(), 124.26 + 220.0 * (1.4 * 1.4 + 1.3 * 1.3), 1e-9);
}

TEST(DeviceGeometry, PositivePitchLiftsTheFloatRigidly) {
  const DeviceGeometry g = DeviceGeometry::wavestar_1to10();
  const double th = 0.1;
  const Eigen::Vector3d c = g.rotate(g.sphere_centre, th);
  EXPECT_GT(c.z(), g.sphere_centre.z());
  // distances to the hinge and between body points are kept
  EXPECT_NEAR((c - g.hinge).norm(), (g.sphere_centre - g.hinge).norm(), 1e-14);
  EXPECT_NEAR((g.rotate(g.cog, th) - c).norm(), (g.cog - g.sphere_centre).norm(), 1e-14);
  // the axis turns by θ
  EXPECT_NEAR(std::acos(g.float_axis(th).z()), th, 1e-14);
  // derivative against a central difference
  const double h = 1e-6;
  const Eigen::Vector3d fd = (g.rotate(g.cog, th + h) - g.rotate(g.cog, th - h)) / (2 * h);
  EXPECT_LT((fd - g.rotate_derivative(g.cog, th)).norm(), 1e-8);
  // mirror device (float up-wave of the hinge): θ > 0 still lifts it
  DeviceGeometry m = g;
  m.hinge.x() = g.sphere_centre.x() + 1.598;
  EXPECT_GT(m.rotate(m.sphere_centre, th).z(), m.sphere_centre.z());
}

TEST(DeviceGeometry, PtoLeverIsTheDerivativeOfTheCylinderLength) {
  const DeviceGeometry g = DeviceGeometry::wavestar_1to10();
  EXPECT_NEAR((g.pto_fixed - g.hinge).norm(), 0.824, 1e-12);
  EXPECT_NEAR((g.pto_arm - g.hinge).norm(), 0.4, 1e-12);
  // ±0.4 rad spans fully submerged to fully dry (the float's draught is 0.4 m at a 1.6 m lever)
  for (double th = -0.4; th <= 0.4; th += 0.05) {
    const double h = 1e-6;
    const double fd = (g.pto_length(th + h) - g.pto_length(th - h)) / (2 * h);
    EXPECT_NEAR(g.pto_lever(th), fd, 1e-8);
    // lifting lengthens the cylinder (seed §3.2.2) and the lever stays well away from zero
    EXPECT_GT(g.pto_lever(th), 0.2) << "theta " << th;
  }
  std::printf("PTO: X_c(0) = %.4f m, lever dX_c/dθ(0) = %.4f m/rad\n", g.pto_length(0.0),
              g.pto_lever(0.0));
}

TEST(DeviceGeometry, FroudeScaling) {
  const DeviceGeometry g = DeviceGeometry::wavestar_1to10();
  for (double s : {5.0, 10.0}) {
    const DeviceGeometry d = g.scaled(s);
    EXPECT_NEAR(2.0 * d.radius, s, 1e-12);
    EXPECT_NEAR(d.mass, 220.0 * s * s * s, 1e-9 * d.mass);
    EXPECT_NEAR(d.inertia_about_hinge(), g.inertia_about_hinge() * std::pow(s, 5), 1e-9 * d.mass);
    EXPECT_NEAR(d.pto_lever(0.1), s * g.pto_lever(0.1), 1e-12 * s);
    EXPECT_NEAR(d.draught(), 0.4 * s, 1e-12);
  }
  DeviceGeometry two_d = g;
  two_d.shape = wec::geometry::FloatShape::CylinderSection2D;
  EXPECT_NEAR(two_d.scaled(5.0).mass, 220.0 * 25.0, 1e-9);  // per metre: s²
  EXPECT_THROW(g.scaled(-1.0), wec::geometry::GeometryError);
}

TEST(DeviceGeometry, ContainsAndVolume) {
  const DeviceGeometry g = DeviceGeometry::wavestar_1to10();
  EXPECT_TRUE(g.float_contains(g.sphere_centre, 0.0));
  EXPECT_TRUE(g.float_contains(g.sphere_centre + Eigen::Vector3d(0, 0, -0.49), 0.0));
  EXPECT_FALSE(g.float_contains(g.sphere_centre + Eigen::Vector3d(0.45, 0, -0.45), 0.0));
  EXPECT_TRUE(g.float_contains(g.sphere_centre + Eigen::Vector3d(0.45, 0, 0.2), 0.0));
  EXPECT_FALSE(g.float_contains(g.sphere_centre + Eigen::Vector3d(0.0, 0, 0.23), 0.0));
  // rotated point of the body stays inside
  const Eigen::Vector3d p = g.sphere_centre + Eigen::Vector3d(0.4, 0.1, 0.15);
  EXPECT_TRUE(g.float_contains(g.rotate(p, 0.3), 0.3));
  EXPECT_NEAR(g.float_volume(), 2.0 / 3.0 * pi * 0.125 + pi * 0.25 * 0.22, 1e-15);
}

TEST(DeviceGeometry, ReadsTheDeviceTable) {
  auto d = Dictionary::from_string(device_text(), "dev.toml");
  const DeviceGeometry g = DeviceGeometry::from_section(d->root().section("device"));
  EXPECT_NO_THROW(d->check_all_used());
  EXPECT_EQ(g.mass, 220.0);
  EXPECT_EQ(g.hinge, Eigen::Vector3d(3.402, 0.0, 1.694));
}

TEST(DeviceGeometry, BadDeviceTablesNameTheKey) {
  EXPECT_NE(error_of(device_text("-1.0")).find("key 'device.mass'"), std::string::npos)
      << error_of(device_text("-1.0"));
  std::string no_mass = device_text();
  no_mass.replace(no_mass.find("mass = 220.0\n"), 13, "");
  EXPECT_NE(error_of(no_mass).find("device.mass"), std::string::npos) << error_of(no_mass);
  std::string bad_inertia = device_text();
  bad_inertia.replace(bad_inertia.find("124.26"), 6, "0.0");
  EXPECT_NE(error_of(bad_inertia).find("device.inertia_cog"), std::string::npos);
  std::string hinge_inside = device_text();
  hinge_inside.replace(hinge_inside.find("[3.402, 0.0, 1.694]"), 19, "[5.0, 0.0, 0.2]");
  EXPECT_NE(error_of(hinge_inside).find("hinge"), std::string::npos) << error_of(hinge_inside);
}
