#include "rom/linear_theory.hpp"

#include <cmath>
#include <complex>

#include "rom/hydrostatics.hpp"

namespace wec::rom {

LinearCoefficients linearise(const Device& d, double omega) {
  const Hydrostatics hs(d.geometry, d.water.density, d.water.gravity);
  LinearCoefficients c;
  c.omega = omega;
  c.theta_eq = hs.equilibrium_angle();
  c.inertia = d.geometry.inertia_about_hinge();
  c.added_inertia = d.hydro.added_inertia_at(omega);
  c.damping = d.hydro.damping_at(omega);
  c.stiffness = hs.stiffness(c.theta_eq) + d.hydro.added_stiffness + d.pto.stiffness;
  c.pto_stiffness = d.pto.stiffness;
  c.lever = d.pto.kind == PtoKind::Rotary ? 1.0 : d.geometry.pto_lever(c.theta_eq);
  c.excitation_amplitude = d.hydro.excitation_amplitude_at(omega);
  c.excitation_phase = d.hydro.excitation_phase_at(omega);
  return c;
}

LinearResponse linear_response(const LinearCoefficients& c, double a, double C) {
  const double w = c.omega;
  const double cr = C * c.lever * c.lever;
  const std::complex<double> z(c.stiffness - w * w * (c.inertia + c.added_inertia),
                               w * (c.damping + cr));
  const std::complex<double> phi = std::polar(c.excitation_amplitude * a, c.excitation_phase) / z;
  return {std::abs(phi), std::arg(phi), 0.5 * cr * w * w * std::norm(phi)};
}

double linear_optimal_damping(const LinearCoefficients& c) {
  const double w = c.omega;
  const double x = c.stiffness / w - w * (c.inertia + c.added_inertia);
  return std::sqrt(c.damping * c.damping + x * x) / (c.lever * c.lever);
}

LinearCoefficients with_pto_stiffness(LinearCoefficients c, double K_pto) {
  c.stiffness += K_pto - c.pto_stiffness;
  c.pto_stiffness = K_pto;
  return c;
}

LinearReactiveOptimum linear_reactive_optimum(const LinearCoefficients& c) {
  const double w = c.omega;
  return {c.damping / (c.lever * c.lever),
          w * w * (c.inertia + c.added_inertia) - (c.stiffness - c.pto_stiffness)};
}

}  // namespace wec::rom
