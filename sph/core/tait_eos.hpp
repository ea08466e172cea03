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

// (1 + x)^(1/gamma) - 1: the relative density change for a pressure change x B, which the
// Fourtakas et al. (2019) density diffusion needs for every fluid pair. In tank scenes
// |x| = rho0 g |z_ij| / B < 1e-2 (c0 >= 10 sqrt(g H), |z_ij| < 2h), where a 5-term binomial
// series is exact to 1e-11 relative; std::pow there took a third of the 2D dam break's run time.
class TaitRootMinusOne {
 public:
  explicit TaitRootMinusOne(double gamma) : a_(1.0 / gamma) {
    double c = a_;
    for (int n = 0; n < kTerms; ++n) {
      coeff_[n] = c;  // binomial(a, n + 1)
      c *= (a_ - (n + 1)) / (n + 2);
    }
  }
  double operator()(double x) const {
    if (!(std::abs(x) < kSeriesLimit)) return std::pow(std::fmax(1.0 + x, 0.0), a_) - 1.0;
    double sum = coeff_[kTerms - 1];
    for (int n = kTerms - 2; n >= 0; --n) sum = sum * x + coeff_[n];
    return sum * x;
  }
  static constexpr double kSeriesLimit = 1e-2;

 private:
  static constexpr int kTerms = 5;
  double a_;
  double coeff_[kTerms];
};

}  // namespace wec::sph
