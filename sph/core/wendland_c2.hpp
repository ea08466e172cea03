#pragma once
// Wendland C2 kernel (Wendland 1995): W(q) = a_D (1 - q/2)^4 (2q + 1), 0 <= q = r/h <= 2,
// a_D = 7/(4 pi h^2) in 2D and 21/(16 pi h^3) in 3D.
#include <numbers>

namespace wec::sph {

template <int Dim>
struct WendlandC2 {
  static_assert(Dim == 2 || Dim == 3);
  double h = 0.0;
  double norm = 0.0;  // a_D
  double inv_h = 0.0;
  double grad_norm = 0.0;  // -5 a_D / h^2, so grad_factor = grad_norm (1 - q/2)^3

  explicit WendlandC2(double smoothing_length) : h(smoothing_length), inv_h(1.0 / h) {
    norm = Dim == 2 ? 7.0 / (4.0 * std::numbers::pi * h * h)
                    : 21.0 / (16.0 * std::numbers::pi * h * h * h);
    grad_norm = -5.0 * norm / (h * h);
  }
  double support() const { return 2.0 * h; }
  double support2() const { return 4.0 * h * h; }

  // W(r).
  double value(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double a = 1.0 - 0.5 * q;
    const double a2 = a * a;
    return norm * a2 * a2 * (2.0 * q + 1.0);
  }
  // a_D h^Dim, the normalisation without its smoothing length
  static constexpr double kNormCoefficient =
      Dim == 2 ? 7.0 / (4.0 * std::numbers::pi) : 21.0 / (16.0 * std::numbers::pi);

  // grad_factor(r) of the kernel of smoothing length 1 / inv_h, for r < 2 / inv_h (no test, so
  // that a loop of these vectorises): the variable-resolution pair loop's kernel of h_ij.
  static double grad_factor_of(double r, double inv_h) {
    const double a = 1.0 - 0.5 * r * inv_h;
    const double inv_h2 = inv_h * inv_h;
    const double inv_h_dim2 = Dim == 2 ? inv_h2 * inv_h2 : inv_h2 * inv_h2 * inv_h;
    return -5.0 * kNormCoefficient * inv_h_dim2 * a * a * a;
  }

  // (dW/dr) / r, so that grad_i W_ij = r_ij * grad_factor(|r_ij|); never positive.
  double grad_factor(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double a = 1.0 - 0.5 * q;
    return grad_norm * a * a * a;
  }
};

}  // namespace wec::sph
