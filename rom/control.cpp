#include "rom/control.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlopt.h>

namespace wec::rom {

ControlKind parse_control(const std::string& name) {
  if (name == "damping") return ControlKind::Damping;
  if (name == "damping+stiffness") return ControlKind::DampingStiffness;
  throw std::invalid_argument("control '" + name + "' unknown (damping, damping+stiffness)");
}

const char* control_name(ControlKind k) {
  return k == ControlKind::Damping ? "damping" : "damping+stiffness";
}

namespace {

struct Ratio {
  const char* name;
  double value;
};

// response / limit for each finite limit (pitch: the larger of the two sides)
std::vector<Ratio> ratios(const Limits& l, const ControlResponse& r) {
  std::vector<Ratio> v;
  if (std::isfinite(l.pitch_up) || std::isfinite(l.pitch_down))
    v.push_back({"pitch", std::max(r.pitch_up / l.pitch_up, r.pitch_down / l.pitch_down)});
  if (std::isfinite(l.force)) v.push_back({"force", r.force / l.force});
  if (std::isfinite(l.stroke)) v.push_back({"stroke", r.stroke / l.stroke});
  return v;
}

std::string limit_label(const Limits& l, const std::string& name) {
  if (name == "pitch")
    return fmt::format("pitch excursion{}",
                       l.pitch_source.empty() ? "" : " (" + l.pitch_source + ")");
  if (name == "force") return fmt::format("PTO force {:.5g}", l.force);
  return fmt::format("PTO stroke {:.5g}", l.stroke);
}

// Variables of the search: x0 = log10 C, x1 = K_pto / K_scale (damping+stiffness).
struct Search {
  const std::function<ControlResponse(const Control&)>* evaluate = nullptr;
  ControlOptimum* res = nullptr;
  const ControlOptions* opt = nullptr;
  double K_scale = 1;
  // NLopt asks for the objective and each constraint at the same x: evaluate once
  std::vector<double> last_x;
  ControlResponse last_r;

  Control control(const double* x, unsigned n) const {
    return {std::pow(10.0, x[0]), n > 1 ? x[1] * K_scale : opt->K_fixed};
  }
  const ControlResponse& at(unsigned n, const double* x) {
    if (last_x.size() != n || !std::equal(x, x + n, last_x.begin())) {
      const Control u = control(x, n);
      last_r = (*evaluate)(u);
      res->evaluated.push_back({u, last_r});
      last_x.assign(x, x + n);
    }
    return last_r;
  }
};

double objective(unsigned n, const double* x, double*, void* data) {
  return static_cast<Search*>(data)->at(n, x).mean_power;
}

struct ConstraintData {
  Search* search;
  std::size_t index;  // into ratios()
};

double constraint(unsigned n, const double* x, double*, void* data) {
  auto& c = *static_cast<ConstraintData*>(data);
  const ControlResponse& r = c.search->at(n, x);
  return ratios(c.search->opt->limits, r)[c.index].value - 1.0;
}

void check_result(nlopt_result r, const char* stage) {
  if (r < 0 && r != NLOPT_ROUNDOFF_LIMITED)
    throw std::runtime_error(fmt::format("control optimisation: NLopt {} failed ({})", stage,
                                         nlopt_result_to_string(r)));
}

// The best evaluated point with violation <= tol; or, with none, the least violating one.
const ControlPoint* best_point(const ControlOptimum& res, const Limits& l, double tol,
                               bool* feasible) {
  const ControlPoint* best = nullptr;
  for (const auto& p : res.evaluated)
    if (l.violation(p.r) <= tol && (!best || p.r.mean_power > best->r.mean_power)) best = &p;
  *feasible = best != nullptr;
  if (best) return best;
  for (const auto& p : res.evaluated)
    if (!best || l.violation(p.r) < l.violation(best->r)) best = &p;
  return best;
}

}  // namespace

bool Limits::any() const {
  return std::isfinite(pitch_up) || std::isfinite(pitch_down) || std::isfinite(force) ||
         std::isfinite(stroke);
}

double Limits::violation(const ControlResponse& r) const {
  double v = -std::numeric_limits<double>::infinity();
  for (const auto& q : ratios(*this, r)) v = std::max(v, q.value - 1.0);
  return v;
}

std::vector<std::string> Limits::active(const ControlResponse& r, double tolerance) const {
  std::vector<std::string> names;
  for (const auto& q : ratios(*this, r))
    if (q.value - 1.0 >= -tolerance) names.push_back(limit_label(*this, q.name));
  return names;
}

Limits device_limits(const PtoSpec& pto, double theta_eq) {
  Limits l;
  if (pto.end_stops) {
    const auto [lo, hi] = *pto.end_stops;
    l.pitch_up = hi - theta_eq;
    l.pitch_down = theta_eq - lo;
    l.pitch_source =
        fmt::format("end stops [{:.4g}, {:.4g}] rad, theta_eq {:.4g} rad", lo, hi, theta_eq);
  }
  if (pto.max_force) l.force = *pto.max_force;
  if (pto.max_stroke) l.stroke = *pto.max_stroke;
  return l;
}

Limits tighter(const Limits& a, const Limits& b) {
  Limits l;
  l.pitch_up = std::min(a.pitch_up, b.pitch_up);
  l.pitch_down = std::min(a.pitch_down, b.pitch_down);
  l.force = std::min(a.force, b.force);
  l.stroke = std::min(a.stroke, b.stroke);
  l.pitch_source = a.pitch_source.empty()   ? b.pitch_source
                   : b.pitch_source.empty() ? a.pitch_source
                                            : a.pitch_source + "; " + b.pitch_source;
  return l;
}

ControlOptions control_options(const LinearCoefficients& lc, ControlKind kind,
                               const OptimiseOptions& base) {
  ControlOptions o;
  o.kind = kind;
  o.damping = base;
  o.K_fixed = lc.pto_stiffness;
  if (kind == ControlKind::Damping) {
    o.damping.centre = linear_optimal_damping(lc);
    o.start = {o.damping.centre, o.K_fixed};
    return o;
  }
  const LinearReactiveOptimum ro = linear_reactive_optimum(lc);
  const double K = lc.stiffness - lc.pto_stiffness;
  o.damping.centre = ro.C;
  o.K_min = -0.9 * std::abs(K);
  o.K_max = std::abs(K) + 2 * std::max(0.0, ro.K_pto);
  o.start = {ro.C, std::clamp(ro.K_pto, o.K_min, o.K_max)};
  return o;
}

ControlOptimum optimise_control(const std::function<ControlResponse(const Control&)>& evaluate,
                                const ControlOptions& o) {
  const bool two = o.kind == ControlKind::DampingStiffness;
  if (two && !(o.K_max > o.K_min))
    throw std::invalid_argument(
        fmt::format("optimise: K_pto bounds [{:g}, {:g}] need K_min < K_max", o.K_min, o.K_max));
  if (two && o.K_scan_points < 2)
    throw std::invalid_argument("optimise: the K_pto scan needs at least 2 points");
  ControlOptimum res;
  Search s;
  s.evaluate = &evaluate;
  s.res = &res;
  s.opt = &o;
  const unsigned n = two ? 2 : 1;
  double lo[2], hi[2], step[2];

  // ---- unconstrained optimum ----
  if (!two) {
    // the 1-D scan + local refinement of optimise_damping (peaks, multi-modality, bracket)
    res.damping_scan = optimise_damping(
        [&](double C) {
          const double x = std::log10(C);
          return s.at(1, &x).mean_power;
        },
        o.damping);
    res.method = res.damping_scan.method;
    lo[0] = std::log10(res.damping_scan.C_min);
    hi[0] = std::log10(res.damping_scan.C_max);
    step[0] = (hi[0] - lo[0]) / (std::max(o.damping.scan_points, 3) - 1);
  } else {
    // coarse grid in (log10 C, K_pto) plus the start point, then BOBYQA over the whole box
    const auto& d = o.damping;
    const double C_min = d.C_min > 0 ? d.C_min : d.centre * std::pow(10.0, -d.decades);
    const double C_max = d.C_max > 0 ? d.C_max : d.centre * std::pow(10.0, d.decades);
    if (!(C_min > 0) || !(C_max > C_min) || d.scan_points < 2)
      throw std::invalid_argument(
          fmt::format("optimise: bounds [{:g}, {:g}] are not 0 < C_min < C_max", C_min, C_max));
    s.K_scale = std::max(std::abs(o.K_min), std::abs(o.K_max));
    lo[0] = std::log10(C_min);
    hi[0] = std::log10(C_max);
    lo[1] = o.K_min / s.K_scale;
    hi[1] = o.K_max / s.K_scale;
    step[0] = (hi[0] - lo[0]) / (d.scan_points - 1);
    step[1] = (hi[1] - lo[1]) / (o.K_scan_points - 1);
    double blo[2] = {lo[0], lo[1]}, bhi[2] = {hi[0], hi[1]};
    if (o.coarse_scan) {
      for (int i = 0; i < d.scan_points; ++i)
        for (int j = 0; j < o.K_scan_points; ++j) {
          const double x[2] = {lo[0] + step[0] * i, lo[1] + step[1] * j};
          s.at(2, x);
        }
    } else {
      if (!(o.start.C > 0)) throw std::invalid_argument("optimise: no start point without a scan");
      const double xs[2] = {std::log10(o.start.C), o.start.K_pto / s.K_scale};
      const double dk = o.local_K_fraction * (hi[1] - lo[1]);
      blo[0] = std::max(lo[0], xs[0] - o.local_decades);
      bhi[0] = std::min(hi[0], xs[0] + o.local_decades);
      blo[1] = std::max(lo[1], xs[1] - dk);
      bhi[1] = std::min(hi[1], xs[1] + dk);
      step[0] = 0.25 * (bhi[0] - blo[0]);
      step[1] = 0.25 * (bhi[1] - blo[1]);
    }
    if (o.start.C > 0) {
      const double x[2] = {std::clamp(std::log10(o.start.C), lo[0], hi[0]),
                           std::clamp(o.start.K_pto / s.K_scale, lo[1], hi[1])};
      s.at(2, x);
    }
    const ControlPoint* best =
        &*std::max_element(res.evaluated.begin(), res.evaluated.end(),
                           [](auto& a, auto& b) { return a.r.mean_power < b.r.mean_power; });
    double x[2] = {std::log10(best->u.C), best->u.K_pto / s.K_scale}, f = 0;
    nlopt_opt opt = nlopt_create(d.local == "cobyla" ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA, 2);
    nlopt_set_lower_bounds(opt, blo);
    nlopt_set_upper_bounds(opt, bhi);
    nlopt_set_max_objective(opt, objective, &s);
    const double xtol[2] = {d.xtol_log10, 1e-5};
    nlopt_set_xtol_abs(opt, xtol);
    nlopt_set_maxeval(opt, 4 * d.max_local_evaluations);
    nlopt_set_initial_step(opt, step);
    const nlopt_result r = nlopt_optimize(opt, x, &f);
    nlopt_destroy(opt);
    check_result(r, "local search");
    res.method = o.coarse_scan ? fmt::format("grid({}x{}{})+{}", d.scan_points, o.K_scan_points,
                                             o.start.C > 0 ? "+start" : "", d.local)
                               : fmt::format("start+{} (local box)", d.local);
    if (!o.coarse_scan)  // the constrained stage stays near the start too
      for (int k = 0; k < 2; ++k) lo[k] = blo[k], hi[k] = bhi[k];
  }
  bool feasible = true;
  const ControlPoint free = *best_point(res, Limits{}, 0.0, &feasible);
  res.u = free.u;
  res.r = free.r;

  // ---- limits ----
  if (o.limits.any() && o.limits.violation(free.r) > 0) {
    res.constrained = true;
    // start from the best feasible point seen (or the least violating one)
    const ControlPoint start = *best_point(res, o.limits, 0.0, &feasible);
    double x[2] = {std::log10(start.u.C), two ? start.u.K_pto / s.K_scale : 0.0}, f = 0;
    nlopt_opt opt = nlopt_create(NLOPT_LN_COBYLA, n);
    nlopt_set_lower_bounds(opt, lo);
    nlopt_set_upper_bounds(opt, hi);
    nlopt_set_max_objective(opt, objective, &s);
    const auto count = ratios(o.limits, start.r).size();
    std::vector<ConstraintData> cd;
    for (std::size_t k = 0; k < count; ++k) cd.push_back({&s, k});
    for (auto& c : cd) nlopt_add_inequality_constraint(opt, constraint, &c, 1e-8);
    const double xtol[2] = {0.1 * o.damping.xtol_log10, 1e-6};
    nlopt_set_xtol_abs(opt, xtol);
    nlopt_set_maxeval(opt, o.max_constrained_evaluations);
    const double st[2] = {0.5 * step[0], two ? 0.5 * step[1] : 0.0};
    nlopt_set_initial_step(opt, st);
    const nlopt_result r = nlopt_optimize(opt, x, &f);
    nlopt_destroy(opt);
    check_result(r, "constrained search (COBYLA)");
    std::vector<std::string> names;
    for (const auto& q : ratios(o.limits, start.r)) names.push_back(q.name);
    res.method += fmt::format("+cobyla(constraints: {})", fmt::join(names, ", "));
    const ControlPoint* best = best_point(res, o.limits, 1e-4, &feasible);
    res.u = best->u;
    res.r = best->r;
    res.feasible = feasible;
  }
  res.active = o.limits.active(res.r);
  res.evaluations = static_cast<int>(res.evaluated.size());
  return res;
}

}  // namespace wec::rom
