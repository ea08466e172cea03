#include "rom/optimise.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <nlopt.h>

namespace wec::rom {

namespace {

struct Objective {
  const std::function<double(double)>* power;
  std::vector<PowerPoint>* evaluated;
  int count = 0;
};

double objective(unsigned, const double* x, double*, void* data) {
  auto& o = *static_cast<Objective*>(data);
  const double C = std::pow(10.0, x[0]);
  const double P = (*o.power)(C);
  o.evaluated->push_back({C, P});
  ++o.count;
  return P;
}

// Local maximisation of P on [lo, hi] (log10 C) from x0; returns the best (x, P).
std::pair<double, double> refine(Objective& obj, double lo, double hi, double x0,
                                 const OptimiseOptions& opt) {
  const nlopt_algorithm alg = opt.local == "cobyla" ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA;
  nlopt_opt o = nlopt_create(alg, 1);
  nlopt_set_lower_bounds1(o, lo);
  nlopt_set_upper_bounds1(o, hi);
  nlopt_set_max_objective(o, objective, &obj);
  nlopt_set_xtol_abs1(o, opt.xtol_log10);
  nlopt_set_maxeval(o, opt.max_local_evaluations);
  double step = 0.25 * (hi - lo);
  nlopt_set_initial_step(o, &step);
  double x = std::clamp(x0, lo, hi), f = 0;
  const nlopt_result r = nlopt_optimize(o, &x, &f);
  nlopt_destroy(o);
  if (r < 0 && r != NLOPT_ROUNDOFF_LIMITED)
    throw std::runtime_error(fmt::format("damping optimisation: NLopt local search failed ({})",
                                         nlopt_result_to_string(r)));
  return {x, f};
}

}  // namespace

Optimum optimise_damping(const std::function<double(double)>& power, const OptimiseOptions& opt) {
  if (opt.local != "bobyqa" && opt.local != "cobyla")
    throw std::invalid_argument("optimise: local method '" + opt.local +
                                "' unknown (bobyqa, cobyla)");
  if (opt.global != "scan" && opt.global != "direct-l")
    throw std::invalid_argument("optimise: global method '" + opt.global +
                                "' unknown (scan, direct-l)");
  if (opt.scan_points < 3) throw std::invalid_argument("optimise: scan needs at least 3 points");
  Optimum res;
  res.C_min = opt.C_min > 0 ? opt.C_min : opt.centre * std::pow(10.0, -opt.decades);
  res.C_max = opt.C_max > 0 ? opt.C_max : opt.centre * std::pow(10.0, opt.decades);
  if (!(res.C_min > 0) || !(res.C_max > res.C_min) || !std::isfinite(res.C_max))
    throw std::invalid_argument(fmt::format(
        "optimise: bounds [{:g}, {:g}] are not 0 < C_min < C_max", res.C_min, res.C_max));
  const double lo = std::log10(res.C_min), hi = std::log10(res.C_max);
  Objective obj{&power, &res.evaluated};

  // coarse global bracket
  if (opt.global == "scan") {
    for (int i = 0; i < opt.scan_points; ++i) {
      double x = lo + (hi - lo) * i / (opt.scan_points - 1);
      objective(1, &x, nullptr, &obj);
    }
  } else {
    nlopt_opt o = nlopt_create(NLOPT_GN_DIRECT_L, 1);
    nlopt_set_lower_bounds1(o, lo);
    nlopt_set_upper_bounds1(o, hi);
    nlopt_set_max_objective(o, objective, &obj);
    nlopt_set_maxeval(o, opt.scan_points);
    double x = 0.5 * (lo + hi), f = 0;
    nlopt_optimize(o, &x, &f);  // stops at maxeval by design
    nlopt_destroy(o);
  }
  res.global_evaluations = obj.count;
  res.method = fmt::format("{}({})+{}", opt.global, res.global_evaluations, opt.local);

  // peaks of the coarse curve (sorted by C; equal-C points from DIRECT merged)
  std::vector<PowerPoint> coarse = res.evaluated;
  std::sort(coarse.begin(), coarse.end(), [](auto& a, auto& b) { return a.C < b.C; });
  const double pmax =
      std::max_element(coarse.begin(), coarse.end(), [](auto& a, auto& b) { return a.P < b.P; })->P;
  const double eps = 1e-9 * std::abs(pmax);
  std::vector<std::size_t> peaks;
  for (std::size_t i = 0; i < coarse.size(); ++i) {
    const bool left = i == 0 || coarse[i].P > coarse[i - 1].P + eps;
    const bool right = i + 1 == coarse.size() || coarse[i].P > coarse[i + 1].P + eps;
    if (left && right) peaks.push_back(i);
  }
  if (peaks.empty()) {  // flat curve (e.g. no excitation): take the largest
    for (std::size_t i = 0; i < coarse.size(); ++i)
      if (coarse[i].P == pmax) peaks.push_back(i);
    peaks.resize(1);
  }
  res.peaks = static_cast<int>(peaks.size());
  res.multimodal = peaks.size() > 1;

  // refine every peak locally between its neighbours
  double best_x = 0, best_p = -std::numeric_limits<double>::infinity();
  for (std::size_t k : peaks) {
    const double a = std::log10(coarse[k == 0 ? 0 : k - 1].C);
    const double b = std::log10(coarse[std::min(k + 1, coarse.size() - 1)].C);
    const auto [x, p] = refine(obj, a, b, std::log10(coarse[k].C), opt);
    res.peak_C.push_back(std::pow(10.0, x));
    if (p > best_p) {
      best_p = p;
      best_x = x;
      res.local_lo = std::pow(10.0, a);
      res.local_hi = std::pow(10.0, b);
      res.at_bound = k == 0 || k + 1 == coarse.size();
    }
  }
  // the best point seen (NLopt returns its best, but a scan point can tie)
  res.C_opt = std::pow(10.0, best_x);
  res.P_opt = best_p;
  res.evaluations = obj.count;
  res.local_evaluations = res.evaluations - res.global_evaluations;
  std::sort(res.evaluated.begin(), res.evaluated.end(), [](auto& a, auto& b) { return a.C < b.C; });
  return res;
}

}  // namespace wec::rom
