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
// |x| = rho0 g |z_ij| / B = gamma g |z_ij| / c0^2 reaches 0.02 (c0 = 10 sqrt(g H), |z_ij| < 2h:
// the 3D float cases at dp 0.2 m), so an 8-term binomial series covers |x| < 0.05 (exact there to
// about 3e-12 relative). std::pow took a third of the 2D dam break's run time; with the series
// only below 0.01 it still took 13% of a 3D float run's, and this form runs that case 9% faster
// (docs/PERFORMANCE.md).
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
    // Estrin's scheme: four dependent multiply-adds instead of Horner's eight (the pair loop
    // waits on this chain)
    const double x2 = x * x, x4 = x2 * x2;
    const double p01 = coeff_[0] + coeff_[1] * x, p23 = coeff_[2] + coeff_[3] * x;
    const double p45 = coeff_[4] + coeff_[5] * x, p67 = coeff_[6] + coeff_[7] * x;
    return x * ((p01 + x2 * p23) + x4 * (p45 + x2 * p67));
  }
  // f(x) and f(-x) together, as a symmetric pair loop needs both ends of a pair: the series is
  // x (E(x^2) + x O(x^2)), so f(+-x) = +-x E + x^2 O from one evaluation of E and O.
  void at_plus_minus(double x, double& at_plus, double& at_minus) const {
    if (!(std::abs(x) < kSeriesLimit)) {
      at_plus = (*this)(x);
      at_minus = (*this)(-x);
      return;
    }
    series_plus_minus(x, at_plus, at_minus);
  }
  // The same by the series alone, for |x| < kSeriesLimit (no branch, so a loop over pairs
  // vectorises).
  void series_plus_minus(double x, double& at_plus, double& at_minus) const {
    const double x2 = x * x, x4 = x2 * x2;
    const double even = (coeff_[0] + x2 * coeff_[2]) + x4 * (coeff_[4] + x2 * coeff_[6]);
    const double odd = (coeff_[1] + x2 * coeff_[3]) + x4 * (coeff_[5] + x2 * coeff_[7]);
    const double xe = x * even, x2o = x2 * odd;
    at_plus = xe + x2o;
    at_minus = x2o - xe;
  }
  static constexpr double kSeriesLimit = 0.05;

 private:
  static constexpr int kTerms = 8;
  double a_;
  double coeff_[kTerms];
};

}  // namespace wec::sph
