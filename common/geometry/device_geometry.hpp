#pragma once
// The pitching float described once, for the SPH bodies (particle generation, PTO) and the ROM
// (hydrostatics, PTO lever): a float (3D: lower hemisphere + cylinder above the sphere centre;
// 2D: lower half-disc + rectangle, per metre of width) rigidly joined by an arm to a hinge.
//
// Coordinates: origin at still water level by the wave maker, x down the tank, y across, z up;
// 2D uses (x, z) with y = 0. θ is the pitch about the hinge axis (parallel to y); θ > 0 lifts the
// float; θ = 0 is the reference (as-designed) pose given by the numbers below.
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "common/input/parameter_dictionary.hpp"

namespace wec::geometry {

// Thrown for a geometry that makes no sense (negative radius, hinge inside the float, ...).
class GeometryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class FloatShape {
  HemisphereCylinder,  // 3D: lower hemisphere radius R + cylinder of radius R above the centre
  CylinderSection2D    // 2D per metre width: lower half-disc radius R + rectangle above the centre
};

struct DeviceGeometry {
  FloatShape shape = FloatShape::HemisphereCylinder;
  double radius = 0.0;           // R, m
  double cylinder_height = 0.0;  // height of the cylinder (rectangle) above the sphere centre, m
  Eigen::Vector3d sphere_centre = Eigen::Vector3d::Zero();  // absolute, at θ = 0
  Eigen::Vector3d hinge = Eigen::Vector3d::Zero();          // a point on the hinge axis
  double mass = 0.0;                                        // kg (2D: kg per metre of width)
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();            // absolute, at θ = 0
  double inertia_cog = 0.0;  // pitch inertia about the CoG, kg·m² (2D: per metre)
  Eigen::Vector3d pto_fixed = Eigen::Vector3d::Zero();  // PTO cylinder end on the support
  Eigen::Vector3d pto_arm = Eigen::Vector3d::Zero();    // PTO cylinder end on the arm, at θ = 0

  bool is_2d() const { return shape == FloatShape::CylinderSection2D; }
  // +1 when the float is down-wave of the hinge (x_float > x_hinge), else -1: the sense of the
  // rotation in the (x, z) plane that lifts the float.
  double lift_sign() const { return sphere_centre.x() >= hinge.x() ? 1.0 : -1.0; }

  // Rigid pose of a body point p0 (given at θ = 0) at pitch θ.
  Eigen::Vector3d rotate(const Eigen::Vector3d& p0, double theta) const;
  // d/dθ of rotate(p0, θ): the velocity of the point per unit pitch rate.
  Eigen::Vector3d rotate_derivative(const Eigen::Vector3d& p0, double theta) const;
  // A direction (free vector) turned by θ.
  Eigen::Vector3d rotate_direction(const Eigen::Vector3d& d0, double theta) const;
  // Unit float axis (from the sphere centre towards the cylinder) at θ; (0, 0, 1) at θ = 0.
  Eigen::Vector3d float_axis(double theta) const;

  double inertia_about_hinge() const;     // inertia_cog + mass*|cog - hinge|^2 (x, z)
  double pto_length(double theta) const;  // X_c(θ) = |pto_arm(θ) - pto_fixed|
  double pto_lever(double theta) const;   // dX_c/dθ (m/rad), so v_r = pto_lever*θ'
  double float_volume() const;            // m³ (2D: m² = m³ per metre)
  double draught() const;                 // depth of the float bottom below z = 0 at θ = 0
  // Is the absolute point p inside the float at pitch θ? (particle generation)
  bool float_contains(const Eigen::Vector3d& p, double theta) const;

  // Froude scaling by s about the origin: lengths*s, mass*s^3, inertia*s^5
  // (2D per metre of width: mass*s^2, inertia*s^4).
  DeviceGeometry scaled(double s) const;
  // Throws GeometryError when the numbers make no sense (one line naming what failed).
  void validate() const;

  // The 1:10 Wavestar-like float of the seed paper (docs/DESIGN.md "The device") with the PTO
  // points documented in device_geometry.cpp.
  static DeviceGeometry wavestar_1to10();
  // Reads the [device] table: shape = "hemisphere-cylinder" | "cylinder-section-2d", radius,
  // cylinder_height, sphere_centre, hinge, mass, cog, inertia_cog, pto_fixed, pto_arm
  // (3-vectors [x, y, z]; 2D files give y = 0; 2D mass and inertia per metre of width).
  static DeviceGeometry from_section(const wec::input::Section& device);
};

}  // namespace wec::geometry
