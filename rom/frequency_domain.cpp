#include "rom/frequency_domain.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace wec::rom {

ControlResponse frequency_domain_response(const LinearCoefficients& lc,
                                          const std::vector<Harmonic>& harmonics, Sea sea,
                                          const Control& u) {
  const LinearCoefficients c = with_pto_stiffness(lc, u.K_pto);
  const double r = c.lever, cr = u.C * r * r, M = c.inertia + c.added_inertia;
  // sums over harmonics of ½|.|²: pitch, PTO moment, velocity; ½ Re(M̂ conj(V̂)) = mean power
  double s_phi = 0, s_mom = 0, s_vel = 0, cov = 0;
  for (const auto& h : harmonics) {
    const double w = h.omega;
    const std::complex<double> z(c.stiffness - w * w * M, w * (c.damping + cr));
    const double phi2 = h.amplitude * h.amplitude / std::norm(z);  // |Φ|²
    const double vel2 = w * w * phi2;
    s_phi += 0.5 * phi2;
    s_vel += 0.5 * vel2;
    s_mom += 0.5 * (cr * cr * w * w + u.K_pto * u.K_pto) * phi2;
    cov += 0.5 * cr * vel2;  // the spring's moment is in quadrature with the velocity
  }
  ControlResponse out;
  out.mean_power = cov;
  // amplitude (one harmonic: √(2 Σ½|.|²) = |.|) or significant value 2σ = 2 √(Σ½|.|²)
  const double f = sea == Sea::Regular ? std::sqrt(2.0) : 2.0;
  out.pitch_up = out.pitch_down = f * std::sqrt(s_phi);
  out.stroke = r * out.pitch_up;
  out.force = f * std::sqrt(s_mom) / r;
  const double sm = std::sqrt(s_mom), sv = std::sqrt(s_vel);
  if (sm > 0 && sv > 0) {
    if (sea == Sea::Regular) {
      // P(t) = m + a cos(2ωt − δ): m the mean, a = |M̂||V̂|/2; mean of its negative part
      const double m = cov, a = sm * sv;
      out.supplied_power =
          a > m ? (std::sqrt(a * a - m * m) - m * std::acos(m / a)) / std::numbers::pi : 0.0;
    } else {
      const double rho = std::clamp(cov / (sm * sv), -1.0, 1.0);
      out.supplied_power =
          0.5 * sm * sv *
          (2 / std::numbers::pi * (std::sqrt(1 - rho * rho) + rho * std::asin(rho)) - rho);
    }
  }
  return out;
}

}  // namespace wec::rom
