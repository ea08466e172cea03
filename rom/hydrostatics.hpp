#pragma once
// Exact gravity + buoyancy moment about the hinge for the real float shape at any pitch θ,
// against a water plane z = η + slope (x − x_c0) (x_c0 = the sphere centre's x at θ = 0): still
// water (η = 0, slope = 0), or the incident wave's elevation and slope at the float (nonlinear
// hydrostatics against the instantaneous surface). Under a sloped plane the pressure is taken as
// ρ g (plane height − z), so the force is ρ g V (−slope, 0, 1) through the wet centroid: its
// horizontal part −ρ g V ∂η/∂x is the long-wave Froude-Krylov force ρ V ∂u/∂t.
//
// Submerged volume and centroid:
//  * closed-form spherical cap (3D) / circular segment (2D) when the plane cuts only the
//    spherical (circular) part of the float;
//  * otherwise (plane across the cylinder, float tilted beyond the cap case, fully dry, fully
//    submerged) an exact slice integral along the float axis: every slice is a disc (3D) or a
//    chord (2D) cut by a straight line, whose area and centroid are closed-form; the axial
//    integral is split at every kink (sphere/cylinder joint, tangency of the water line). 3D: by
//    tanh-sinh quadrature, accurate to round-off (tests: < 1e-12 against the closed forms);
//    2D: integrated in closed form (circle segment + rectangle pieces).
// rom/surface_clipping.hpp holds the general triangulated-surface clipper used to check this.
#include <stdexcept>

#include <Eigen/Dense>

#include "common/geometry/device_geometry.hpp"

namespace wec::rom {

class HydrostaticsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Submerged {
  double volume = 0.0;                                 // m³ (2D: m² = m³ per metre of width)
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // absolute; meaningless when volume = 0
};

// Closed forms (R the sphere/disc radius, d the height of the centre above the plane, |d| <= R).
double cap_volume(double R, double d);  // sphere ∩ {z < centre − d}: π h²(3R − h)/3, h = R − d
double cap_centroid_depth(double R,
                          double d);  // its centroid below the centre: 3(2R − h)²/(4(3R − h))
double segment_area(double R, double d);  // disc ∩ {z < centre − d}: R² acos(d/R) − d sqrt(R² − d²)
double segment_centroid_depth(double R, double d);  // (2/3)(R² − d²)^{3/2} / area

// The float below the plane at pitch θ by the exact slice integral (any pose; no cap shortcut).
Submerged submerged_by_slices(const geometry::DeviceGeometry& g, double theta, double eta,
                              double slope = 0.0);
// 2D only, any pose: the same slices integrated in closed form (circle-segment and rectangle
// pieces: ∫ sqrt(R² − s²) ds and polynomials between the breakpoints), no quadrature.
Submerged submerged_section_closed_form(const geometry::DeviceGeometry& g, double theta, double eta,
                                        double slope = 0.0);
// The closed-form cap/segment, valid when the plane cuts only the spherical part (else false).
bool submerged_by_cap(const geometry::DeviceGeometry& g, double theta, double eta, Submerged& out,
                      double slope = 0.0);

class Hydrostatics {
 public:
  Hydrostatics(const geometry::DeviceGeometry& geometry, double rho, double g);

  // The float below the water plane z = eta + slope (x − x_c0).
  Submerged submerged(double theta, double eta = 0.0, double slope = 0.0) const;
  // Gravity + buoyancy moment about the hinge, positive when it lifts the float (N·m; 2D N·m/m).
  double moment(double theta, double eta = 0.0, double slope = 0.0) const;
  double buoyancy_moment(double theta, double eta = 0.0, double slope = 0.0) const;
  double gravity_moment(double theta) const;
  double stiffness(double theta) const;  // −dM/dθ at θ (still water), N·m/rad
  // M(θ_eq) = 0 in still water, the stable root nearest θ = 0 (dM/dθ < 0); throws if none.
  double equilibrium_angle() const;

  const geometry::DeviceGeometry& geometry() const { return geometry_; }
  double rho() const { return rho_; }
  double g() const { return g_; }

 private:
  geometry::DeviceGeometry geometry_;
  double rho_, g_;
};

}  // namespace wec::rom
