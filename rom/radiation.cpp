#include "rom/radiation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <nlopt.h>
#include <Eigen/Dense>

namespace wec::rom {

namespace {

// Re of s/(s² + 2ζΩs + Ω²) at s = iω
double section_real(double w, double W, double z) {
  const double a = W * W - w * w, b = 2 * z * W * w;
  return 2 * z * W * w * w / (a * a + b * b);
}

double section_imag_over_w(double w, double W, double z) {
  const double a = W * W - w * w, b = 2 * z * W * w;
  return a / (a * a + b * b);
}

constexpr double kZetaMin = 0.02, kZetaMax = 0.98;  // underdamped sections only

struct FitProblem {
  const HydroTables* tables;
  int n;
  double bmax;
  std::vector<double> gains;  // from the last evaluation
};

// Pole parameters x = (log Ω_j, ζ_j); the gains follow by linear least squares.
double residual(const double* x, FitProblem& p) {
  const auto& w = p.tables->omega;
  const auto& B = p.tables->radiation_damping;
  const std::size_t m = w.size();
  Eigen::MatrixXd G(m, p.n);
  Eigen::VectorXd b(m);
  for (std::size_t i = 0; i < m; ++i) {
    b(i) = B[i] / p.bmax;
    for (int j = 0; j < p.n; ++j) G(i, j) = section_real(w[i], std::exp(x[2 * j]), x[2 * j + 1]);
  }
  const Eigen::VectorXd c = G.colPivHouseholderQr().solve(b);
  p.gains.assign(c.data(), c.data() + p.n);
  for (double& g : p.gains) g *= p.bmax;
  return (G * c - b).squaredNorm();
}

double nlopt_residual(unsigned, const double* x, double*, void* data) {
  return residual(x, *static_cast<FitProblem*>(data));
}

void measure(RadiationStateSpace& ss, const HydroTables& t, double bmax) {
  ss.max_error = ss.max_rel_error = ss.rms_error = 0.0;
  for (std::size_t i = 0; i < t.omega.size(); ++i) {
    const double e = std::abs(ss.damping(t.omega[i]) - t.radiation_damping[i]);
    ss.max_error = std::max(ss.max_error, e / bmax);
    ss.rms_error += (e / bmax) * (e / bmax);
    if (t.radiation_damping[i] >= 0.1 * bmax)
      ss.max_rel_error = std::max(ss.max_rel_error, e / t.radiation_damping[i]);
  }
  ss.rms_error = std::sqrt(ss.rms_error / static_cast<double>(t.omega.size()));
}

RadiationStateSpace fit_order(const HydroTables& t, int n, double bmax) {
  FitProblem p{&t, n, bmax, {}};
  const double lo = std::log(t.omega.front()), hi = std::log(t.omega.back());
  std::vector<double> x(2 * n), xl(2 * n), xu(2 * n);
  // peak of B(ω) as the centre of the starting poles
  const auto peak = std::max_element(t.radiation_damping.begin(), t.radiation_damping.end());
  const double wpk =
      std::log(t.omega[static_cast<std::size_t>(peak - t.radiation_damping.begin())]);
  for (int j = 0; j < n; ++j) {
    const double f = n == 1 ? 0.5 : static_cast<double>(j) / (n - 1);
    x[2 * j] = n == 1 ? wpk : lo + f * (hi - lo);
    x[2 * j + 1] = 0.5;
    xl[2 * j] = lo - 1.5;
    xu[2 * j] = hi + 1.5;
    xl[2 * j + 1] = kZetaMin;
    xu[2 * j + 1] = kZetaMax;
  }
  nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, static_cast<unsigned>(2 * n));
  nlopt_set_lower_bounds(opt, xl.data());
  nlopt_set_upper_bounds(opt, xu.data());
  nlopt_set_min_objective(opt, nlopt_residual, &p);
  nlopt_set_xtol_rel(opt, 1e-8);
  nlopt_set_maxeval(opt, 4000);
  double f = 0;
  nlopt_optimize(opt, x.data(), &f);  // any stop (tolerance, maxeval) leaves the best point in x
  nlopt_destroy(opt);
  residual(x.data(), p);
  RadiationStateSpace ss;
  for (int j = 0; j < n; ++j)
    ss.sections.push_back({p.gains[static_cast<std::size_t>(j)], std::exp(x[2 * j]), x[2 * j + 1]});
  measure(ss, t, bmax);
  return ss;
}

}  // namespace

double RadiationStateSpace::damping(double w) const {
  double s = 0;
  for (const auto& q : sections) s += q.gain * section_real(w, q.omega, q.zeta);
  return s;
}

double RadiationStateSpace::added_inertia(double w) const {
  double s = 0;
  for (const auto& q : sections) s += q.gain * section_imag_over_w(w, q.omega, q.zeta);
  return s;
}

double RadiationStateSpace::impulse_response(double t) const {
  // impulse response of s/(s²+2ζΩs+Ω²) for ζ < 1: e^{−ζΩt}(cos Ω_d t − ζΩ/Ω_d sin Ω_d t)
  double s = 0;
  for (const auto& q : sections) {
    const double wd = q.omega * std::sqrt(1 - q.zeta * q.zeta);
    s += q.gain * std::exp(-q.zeta * q.omega * t) *
         (std::cos(wd * t) - q.zeta * q.omega / wd * std::sin(wd * t));
  }
  return s;
}

std::string RadiationStateSpace::describe() const {
  std::string s = fmt::format(
      "{} sections ({} states), B(omega) fit error max {:.2f}% of max B, "
      "max {:.2f}% where B >= 10% of max, rms {:.2f}%",
      sections.size(), states(), 100 * max_error, 100 * max_rel_error, 100 * rms_error);
  return s;
}

RadiationStateSpace fit_radiation(const HydroTables& tables, int max_sections, double target) {
  const double bmax =
      *std::max_element(tables.radiation_damping.begin(), tables.radiation_damping.end());
  if (!(bmax > 0))
    throw std::invalid_argument("radiation fit: B(omega) is zero everywhere; nothing to fit");
  RadiationStateSpace best;
  for (int n = 1; n <= max_sections; ++n) {
    if (2 * n > static_cast<int>(tables.omega.size())) break;
    RadiationStateSpace ss = fit_order(tables, n, bmax);
    if (best.sections.empty() || ss.max_error < best.max_error) best = ss;
    if (best.max_error <= target) break;
  }
  return best;
}

}  // namespace wec::rom
