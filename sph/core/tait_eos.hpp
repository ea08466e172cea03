#pragma once
// Tait equation of state (Monaghan 1994; seed Eq. 2): p = B [(rho/rho0)^gamma - 1],
// B = c0^2 rho0 / gamma; local sound speed c = c0 (rho/rho0)^((gamma-1)/2).
#include <cmath>

namespace wec::sph {

struct TaitEos {
  double rho0 = 1000.0;
  double c0 = 0.0;
  double gamma = 7.0;
  double b() const { return c0 * c0 * rho0 / gamma; }

  double pressure(double rho) const {
    const double r = rho / rho0;
    if (gamma == 7.0) {
      const double r2 = r * r;
      return b() * (r2 * r2 * r2 * r - 1.0);
    }
    return b() * (std::pow(r, gamma) - 1.0);
  }
  double sound_speed(double rho) const {
    const double r = rho / rho0;
    if (gamma == 7.0) return c0 * r * r * r;
    return c0 * std::pow(r, 0.5 * (gamma - 1.0));
  }
  // Density at which the EOS gives pressure p (inverse of pressure()).
  double density(double p) const { return rho0 * std::pow(1.0 + p / b(), 1.0 / gamma); }
};

}  // namespace wec::sph
