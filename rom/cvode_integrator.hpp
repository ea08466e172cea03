#pragma once
// SUNDIALS CVODE (BDF, Newton with a dense direct linear solver: very large PTO damping makes
// the pitch equation stiff) behind a small interface. One integrator per thread; no globals.
#include <memory>
#include <span>
#include <stdexcept>
#include <vector>

namespace wec::rom {

class IntegrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// dy/dt = f(t, y). Return false from rhs when y is not usable (CVODE then retries smaller).
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual std::size_t size() const = 0;
  virtual bool rhs(double t, const double* y, double* dydt) const = 0;
  // The last quadratures() components are integrals of the others (accumulators: nothing depends
  // on them); rom/runge_kutta.hpp leaves them out of its error test.
  virtual std::size_t quadratures() const { return 0; }
  // Absolute tolerance per component (relative to Tolerances::atol); default all 1.
  virtual double atol_scale(std::size_t /*i*/) const { return 1.0; }
};

struct Tolerances {
  double rtol = 1e-5;
  double atol = 1e-7;
  double max_step = 0.0;  // s; 0 = no limit
  long max_steps = 200000;
  // How rom/power.hpp's simulate() integrates: Auto takes the explicit Dormand–Prince 5(4)
  // (rom/runge_kutta.hpp, several times less time per evaluation) while the model's fastest rate
  // (PitchModel::fastest_rate: damping (B + C r²)/I plus the natural frequencies) is below
  // explicit_rate_limit, where its stability bound does not shorten the steps much, and CVODE's
  // BDF above (very large C is stiff); Bdf: always CVODE (the only path before issue 21's
  // speed-up); RungeKutta: always explicit.
  enum class Method { Auto, Bdf, RungeKutta };
  Method method = Method::Auto;
  double explicit_rate_limit = 150.0;  // 1/s
};

class CvodeIntegrator {
 public:
  CvodeIntegrator(const OdeSystem& system, const Tolerances& tol);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  void start(double t0, std::span<const double> y0);  // (re)initialise
  void advance(double t);                             // integrate to t (interpolated output)
  double time() const { return t_; }
  std::span<const double> state() const;
  std::span<const double> dynamic_state() const { return state(); }  // all of it is integrated
  long steps() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double t_ = 0.0;
};

}  // namespace wec::rom
