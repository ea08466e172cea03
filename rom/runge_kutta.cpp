#include "rom/runge_kutta.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

namespace wec::rom {

namespace {
// Dormand–Prince 5(4) tableau; e = b5 − b4 (the error estimate), b5 = the last row of a.
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                 a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                 a76 = 11.0 / 84;
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;
// DOPRI5's step control: PI controller (β = 0.04), safety 0.9, step ratio in [0.2, 10]
constexpr double safety = 0.9, beta = 0.04, expo = 0.2 - 0.75 * beta, min_ratio = 0.2,
                 max_ratio = 10.0;
}  // namespace

RungeKuttaIntegrator::RungeKuttaIntegrator(const OdeSystem& system, const Tolerances& tol)
    : system_(system), tol_(tol), n_(system.size()) {
  dynamic_ = n_ - std::min(system.quadratures(), n_);
  if (dynamic_ == 0) throw IntegrationError("Runge-Kutta: no dynamic states");
  y_.assign(n_, 0.0);
  y_new_.assign(n_, 0.0);
  y_prev_.assign(n_, 0.0);
  f_prev_.assign(n_, 0.0);
  out_.assign(n_, 0.0);
  stage_.assign(n_, 0.0);
  for (auto& k : k_) k.assign(n_, 0.0);
  atol_.resize(dynamic_);
  for (std::size_t i = 0; i < dynamic_; ++i) atol_[i] = tol.atol * system.atol_scale(i);
}

void RungeKuttaIntegrator::start(double t0, std::span<const double> y0) {
  if (y0.size() != n_) throw IntegrationError("Runge-Kutta start: wrong state size");
  std::copy(y0.begin(), y0.end(), y_.begin());
  std::copy(y0.begin(), y0.end(), out_.begin());
  t_ = t_prev_ = t_out_ = t0;
  h_ = 0;
  err_old_ = 1e-4;
  have_k1_ = false;
  steps_ = rejected_ = 0;
}

double RungeKuttaIntegrator::trial(double h, bool& finite) {
  const OdeSystem& f = system_;
  const double* y = y_.data();
  double* s = stage_.data();
  double *k1 = k_[0].data(), *k2 = k_[1].data(), *k3 = k_[2].data(), *k4 = k_[3].data(),
         *k5 = k_[4].data(), *k6 = k_[5].data(), *k7 = k_[6].data();
  const std::size_t n = n_;
  finite = false;
  for (std::size_t i = 0; i < n; ++i) s[i] = y[i] + h * a21 * k1[i];
  if (!f.rhs(t_ + c2 * h, s, k2)) return 0;
  for (std::size_t i = 0; i < n; ++i) s[i] = y[i] + h * (a31 * k1[i] + a32 * k2[i]);
  if (!f.rhs(t_ + c3 * h, s, k3)) return 0;
  for (std::size_t i = 0; i < n; ++i) s[i] = y[i] + h * (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
  if (!f.rhs(t_ + c4 * h, s, k4)) return 0;
  for (std::size_t i = 0; i < n; ++i)
    s[i] = y[i] + h * (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
  if (!f.rhs(t_ + c5 * h, s, k5)) return 0;
  for (std::size_t i = 0; i < n; ++i)
    s[i] = y[i] + h * (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
  if (!f.rhs(t_ + h, s, k6)) return 0;
  double* yn = y_new_.data();
  for (std::size_t i = 0; i < n; ++i)
    yn[i] = y[i] + h * (a71 * k1[i] + a73 * k3[i] + a74 * k4[i] + a75 * k5[i] + a76 * k6[i]);
  if (!f.rhs(t_ + h, yn, k7)) return 0;
  double sum = 0;
  for (std::size_t i = 0; i < dynamic_; ++i) {
    const double e =
        h * (e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i]);
    const double w = e / (tol_.rtol * std::abs(y[i]) + atol_[i]);
    sum += w * w;
  }
  const double err = std::sqrt(sum / static_cast<double>(dynamic_));
  finite = std::isfinite(err);
  return err;
}

void RungeKuttaIntegrator::advance(double t_out, double stop) {
  if (!(t_out > t_out_)) return;
  stop = std::max(stop, t_out);
  if (!have_k1_) {
    if (!system_.rhs(t_, y_.data(), k_[0].data()))
      throw IntegrationError(
          fmt::format("Runge-Kutta: right-hand side not finite at t = {:.6g} s", t_));
    have_k1_ = true;
  }
  if (!(h_ > 0)) {
    // Hairer's starting step: h0 from |y| / |f|, then h1 from the change of f over h0
    double d0 = 0, d1 = 0;
    for (std::size_t i = 0; i < dynamic_; ++i) {
      const double sc = tol_.rtol * std::abs(y_[i]) + atol_[i];
      d0 += (y_[i] / sc) * (y_[i] / sc);
      d1 += (k_[0][i] / sc) * (k_[0][i] / sc);
    }
    d0 = std::sqrt(d0 / static_cast<double>(dynamic_));
    d1 = std::sqrt(d1 / static_cast<double>(dynamic_));
    double h0 = d0 < 1e-5 || d1 < 1e-5 ? 1e-6 : 0.01 * d0 / d1;
    h0 = std::min(h0, stop - t_);
    for (std::size_t i = 0; i < n_; ++i) stage_[i] = y_[i] + h0 * k_[0][i];
    double d2 = 0;
    if (system_.rhs(t_ + h0, stage_.data(), k_[1].data())) {
      for (std::size_t i = 0; i < dynamic_; ++i) {
        const double sc = tol_.rtol * std::abs(y_[i]) + atol_[i];
        const double d = (k_[1][i] - k_[0][i]) / sc;
        d2 += d * d;
      }
      d2 = std::sqrt(d2 / static_cast<double>(dynamic_)) / h0;
    }
    const double dm = std::max(d1, d2);
    const double h1 = dm <= 1e-15 ? std::max(1e-6, 1e-3 * h0) : std::pow(0.01 / dm, 0.2);
    h_ = std::min(100 * h0, h1);
  }
  const double h_min = 1e-14 * std::max(1.0, std::abs(stop));
  long taken = 0;
  bool last_rejected = false;
  while (t_ < t_out) {  // never past stop: a step that reaches it lands on it
    if (++taken > tol_.max_steps)
      throw IntegrationError(
          fmt::format("Runge-Kutta: more than {} steps from t = {:.6g} s to {:.6g} s",
                      tol_.max_steps, t_, t_out));
    double h = h_;
    if (tol_.max_step > 0) h = std::min(h, tol_.max_step);
    const bool landing = t_ + h >= stop - 1e-12 * std::abs(stop);
    if (landing) h = stop - t_;
    bool finite = false;
    const double err = trial(h, finite);
    if (!finite) {  // as CVODE's recoverable failure: retry much shorter
      ++rejected_;
      h_ = 0.25 * h;
      last_rejected = true;
      if (h_ < h_min)
        throw IntegrationError(fmt::format(
            "Runge-Kutta: right-hand side not finite near t = {:.6g} s (step underflow)", t_));
      continue;
    }
    const double fac11 = std::pow(std::max(err, 1e-300), expo);
    if (err <= 1.0) {
      double ratio = std::clamp(safety / (fac11 * std::pow(err_old_, -beta)), min_ratio, max_ratio);
      if (last_rejected) ratio = std::min(ratio, 1.0);
      err_old_ = std::max(err, 1e-4);
      t_prev_ = t_;
      t_ = landing ? stop : t_ + h;
      std::swap(y_prev_, y_);
      std::swap(y_, y_new_);
      std::swap(f_prev_, k_[0]);
      std::swap(k_[0], k_[6]);  // first same as last
      ++steps_;
      const double next = h * ratio;
      h_ = landing ? std::max(next, h_) : next;  // a step shortened to land keeps the proposal
      last_rejected = false;
    } else {
      ++rejected_;
      h_ = h * std::max(min_ratio, safety / fac11);
      last_rejected = true;
    }
    if (h_ < h_min)
      throw IntegrationError(fmt::format("Runge-Kutta: step underflow at t = {:.6g} s", t_));
  }
  t_out_ = t_out;
  if (t_out >= t_) {  // on the step point
    std::copy(y_.begin(), y_.end(), out_.begin());
    return;
  }
  // cubic Hermite on [t_prev_, t_] from the values and the derivatives (k_[0] = f(t_, y_))
  const double h = t_ - t_prev_, s = (t_out - t_prev_) / h, r = 1 - s;
  const double h00 = (1 + 2 * s) * r * r, h10 = s * r * r * h, h01 = s * s * (3 - 2 * s),
               h11 = -s * s * r * h;
  for (std::size_t i = 0; i < n_; ++i)
    out_[i] = h00 * y_prev_[i] + h10 * f_prev_[i] + h01 * y_[i] + h11 * k_[0][i];
}

}  // namespace wec::rom
