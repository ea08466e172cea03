#include "common/geometry/device_geometry.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace wec::geometry {

namespace {
Eigen::Vector3d vec3(const std::vector<double>& v) {
  return {v[0], v[1], v[2]};
}
}  // namespace

Eigen::Vector3d DeviceGeometry::rotate_direction(const Eigen::Vector3d& d0, double theta) const {
  // Counter-clockwise in the (x, z) plane by lift_sign()*θ: a point down-wave of the hinge rises.
  const double a = lift_sign() * theta;
  const double c = std::cos(a), s = std::sin(a);
  return {c * d0.x() - s * d0.z(), d0.y(), s * d0.x() + c * d0.z()};
}

Eigen::Vector3d DeviceGeometry::rotate(const Eigen::Vector3d& p0, double theta) const {
  return hinge + rotate_direction(p0 - hinge, theta);
}

Eigen::Vector3d DeviceGeometry::rotate_derivative(const Eigen::Vector3d& p0, double theta) const {
  const Eigen::Vector3d r = rotate_direction(p0 - hinge, theta);
  return lift_sign() * Eigen::Vector3d(-r.z(), 0.0, r.x());
}

Eigen::Vector3d DeviceGeometry::float_axis(double theta) const {
  return rotate_direction(Eigen::Vector3d::UnitZ(), theta);
}

double DeviceGeometry::inertia_about_hinge() const {
  const double dx = cog.x() - hinge.x(), dz = cog.z() - hinge.z();
  return inertia_cog + mass * (dx * dx + dz * dz);
}

double DeviceGeometry::pto_length(double theta) const {
  return (rotate(pto_arm, theta) - pto_fixed).norm();
}

double DeviceGeometry::pto_lever(double theta) const {
  const Eigen::Vector3d d = rotate(pto_arm, theta) - pto_fixed;
  return d.dot(rotate_derivative(pto_arm, theta)) / d.norm();
}

double DeviceGeometry::float_volume() const {
  const double r = radius;
  if (is_2d()) return 0.5 * std::numbers::pi * r * r + 2.0 * r * cylinder_height;
  return 2.0 / 3.0 * std::numbers::pi * r * r * r + std::numbers::pi * r * r * cylinder_height;
}

double DeviceGeometry::draught() const {
  return radius - sphere_centre.z();
}

bool DeviceGeometry::float_contains(const Eigen::Vector3d& p, double theta) const {
  const Eigen::Vector3d a = float_axis(theta);
  Eigen::Vector3d d = p - rotate(sphere_centre, theta);
  if (is_2d()) d.y() = 0.0;  // a section: every y belongs to it
  const double s = d.dot(a);
  if (s <= 0.0) return d.squaredNorm() <= radius * radius;
  if (s > cylinder_height) return false;
  return (d - s * a).squaredNorm() <= radius * radius;
}

DeviceGeometry DeviceGeometry::scaled(double s) const {
  if (!(s > 0.0) || !std::isfinite(s))
    throw GeometryError(fmt::format("device scaling: factor {} must be positive", s));
  DeviceGeometry g = *this;
  g.radius *= s;
  g.cylinder_height *= s;
  g.sphere_centre *= s;
  g.hinge *= s;
  g.cog *= s;
  g.pto_fixed *= s;
  g.pto_arm *= s;
  // Froude: mass ~ ρ L^3 and inertia ~ ρ L^5; per metre of width one power of L less.
  const double dm = is_2d() ? 2.0 : 3.0;
  g.mass *= std::pow(s, dm);
  g.inertia_cog *= std::pow(s, dm + 2.0);
  return g;
}

void DeviceGeometry::validate() const {
  auto fail = [](const std::string& m) { throw GeometryError("device geometry: " + m); };
  if (!(radius > 0.0) || !std::isfinite(radius)) fail(fmt::format("radius {} must be > 0", radius));
  if (!(cylinder_height >= 0.0) || !std::isfinite(cylinder_height))
    fail(fmt::format("cylinder_height {} must be >= 0", cylinder_height));
  if (!(mass > 0.0) || !std::isfinite(mass)) fail(fmt::format("mass {} must be > 0", mass));
  if (!(inertia_cog > 0.0) || !std::isfinite(inertia_cog))
    fail(fmt::format("inertia_cog {} must be > 0", inertia_cog));
  for (const auto* v : {&sphere_centre, &hinge, &cog, &pto_fixed, &pto_arm})
    if (!v->allFinite()) fail("a point has a non-finite coordinate");
  if (float_contains(hinge, 0.0)) fail("the hinge lies inside the float");
  const double dxf = sphere_centre.x() - hinge.x(), dzf = sphere_centre.z() - hinge.z();
  if (std::hypot(dxf, dzf) <= radius)
    fail("the hinge is closer to the sphere centre than the radius");
  if (!((pto_arm - pto_fixed).norm() > 0.0)) fail("the PTO attachment points coincide");
}

DeviceGeometry DeviceGeometry::wavestar_1to10() {
  DeviceGeometry g;
  g.shape = FloatShape::HemisphereCylinder;
  // Seed §3.1: hemisphere D = 1 m, total height 0.72 m, draught 0.4 m, sphere centre (5, 0, 0.1).
  g.radius = 0.5;
  g.cylinder_height = 0.72 - 0.5;
  g.sphere_centre = {5.0, 0.0, 0.1};
  // Hinge from a public DualSPHysics model of the same experiment: 1.598 m up-wave of the float
  // axis, 1.694 m above still water.
  g.hinge = {5.0 - 1.598, 0.0, 1.694};
  // Seed §3.1: 220 kg, CoG (1.4, 0, -1.3) m from the pitch axis, 124.26 kg·m² (taken about the
  // CoG).
  g.mass = 220.0;
  g.cog = g.hinge + Eigen::Vector3d(1.4, 0.0, -1.3);
  g.inertia_cog = 124.26;
  // PTO points (not published): the 1:20 WECCCOMP Wavestar linkage scaled by 2. Fixed end 0.824 m
  // straight above the hinge; arm end 0.4 m from the hinge on the arm line (hinge -> sphere centre)
  // extended beyond the hinge, on the side away from the float. Lifting the float then swings the
  // arm end down, away from the fixed end, so X_c grows when the float rises (seed §3.2.2:
  // "positive displacement of the cylinder corresponds to lifting of the float"), and the lever
  // dX_c/dθ ≈ 0.38 m/rad stays well away from zero over the whole motion range.
  g.pto_fixed = g.hinge + Eigen::Vector3d(0.0, 0.0, 0.824);
  const Eigen::Vector3d arm_dir = (g.sphere_centre - g.hinge).normalized();
  g.pto_arm = g.hinge - 0.4 * arm_dir;
  return g;
}

DeviceGeometry DeviceGeometry::from_section(const wec::input::Section& device) {
  using wec::input::Range;
  DeviceGeometry g;
  const std::string shape =
      device.choice("shape", {"hemisphere-cylinder", "cylinder-section-2d"}, "hemisphere-cylinder");
  g.shape = shape == "cylinder-section-2d" ? FloatShape::CylinderSection2D
                                           : FloatShape::HemisphereCylinder;
  g.radius = device.number("radius", Range::positive());
  g.cylinder_height = device.number("cylinder_height", Range::non_negative());
  g.sphere_centre = vec3(device.numbers("sphere_centre", 3));
  g.hinge = vec3(device.numbers("hinge", 3));
  g.mass = device.number("mass", Range::positive());
  g.cog = vec3(device.numbers("cog", 3));
  g.inertia_cog = device.number("inertia_cog", Range::positive());
  g.pto_fixed = vec3(device.numbers("pto_fixed", 3));
  g.pto_arm = vec3(device.numbers("pto_arm", 3));
  if (g.is_2d()) {
    for (const char* key : {"sphere_centre", "hinge", "cog", "pto_fixed", "pto_arm"})
      if (vec3(device.numbers(key, 3)).y() != 0.0)
        device.fail(key, "a 2D device (cylinder-section-2d) needs y = 0");
  }
  try {
    g.validate();
  } catch (const GeometryError& e) {
    device.fail("", e.what());
  }
  return g;
}

}  // namespace wec::geometry
