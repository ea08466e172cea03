#pragma once
// Explicit Runge–Kutta integrator: Dormand–Prince 5(4) (Hairer, Nørsett & Wanner, Solving ODEs I,
// §II.5; the DOPRI5 code's step control), for the pitch model where it is not stiff. Where CVODE's
// BDF spends ~4 µs of vector bookkeeping per step on a 2-state system, a step here is 6 calls of
// the right-hand side and a few dozen flops, and its fifth order takes longer steps at the same
// tolerance. The error test is CVODE's (weighted RMS, weights 1/(rtol |y_i| + atol scale_i)) over
// the dynamic components only: the system's trailing quadratures() components (accumulators) are
// integrated by the same stages but, like CVODE quadratures without error control, do not set
// the step. Output between steps is the cubic Hermite interpolant of the step's ends (values and
// derivatives: error O(h⁴), as CVODE interpolates its own polynomial); a stop time is landed on
// exactly. It stays stable on stiff problems by taking small steps (|λ| h <= ~3.3), so callers
// keep CVODE for those (Tolerances::explicit_rate_limit).
#include <span>
#include <vector>

#include "rom/cvode_integrator.hpp"

namespace wec::rom {

class RungeKuttaIntegrator {
 public:
  RungeKuttaIntegrator(const OdeSystem& system, const Tolerances& tol);
  void start(double t0, std::span<const double> y0);
  // The state at t (interpolated inside a step), integrating as far as needed but never past
  // `stop` (>= t), which is landed on exactly when reached. Throws IntegrationError when the
  // step underflows or max_steps are taken within one call.
  void advance(double t, double stop);
  void advance(double t) { advance(t, t); }  // lands on t
  double time() const { return t_out_; }
  std::span<const double> state() const { return out_; }
  std::span<const double> dynamic_state() const { return {out_.data(), dynamic_}; }
  long steps() const { return steps_; }
  long rejected() const { return rejected_; }

 private:
  // one trial step of h from (t_, y_) into y_new_, with its error estimate (<= 1: accept)
  double trial(double h, bool& finite);

  const OdeSystem& system_;
  Tolerances tol_;
  std::size_t n_, dynamic_;
  std::vector<double> y_, y_new_, k_[7], stage_, atol_;
  std::vector<double> y_prev_, f_prev_, out_;  // the last step's start; the output state
  double t_ = 0, t_prev_ = 0, t_out_ = 0, h_ = 0, err_old_ = 1e-4;
  bool have_k1_ = false;  // k_[0] = f(t_, y_) (first same as last)
  long steps_ = 0, rejected_ = 0;
};

}  // namespace wec::rom
