#include "rom/power_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>

#include <fmt/format.h>

#include "common/input/parameter_dictionary.hpp"
#include "rom/linear_theory.hpp"
#include "rom/optimise.hpp"

namespace wec::rom {

PowerMatrix power_matrix(const Device& device, const Fidelity& fidelity,
                         const PowerMatrixOptions& o) {
  PowerMatrix m;
  m.Hs = o.Hs;
  m.Tp = o.Tp;
  const std::size_t nh = o.Hs.size(), nt = o.Tp.size(), n = nh * nt;
  const double nan = std::nan("");
  m.P.assign(n, nan);
  m.C.assign(n, nan);
  m.cwr_deep.assign(n, nan);
  m.cwr_finite.assign(n, nan);
  m.incident_deep.assign(n, nan);
  m.K_pto.assign(n, nan);
  m.supplied_power.assign(n, nan);
  m.active.assign(n, "");
  m.note.assign(n, "");
  std::shared_ptr<const RadiationStateSpace> memory;
  if (fidelity.radiation_memory)
    memory = std::make_shared<const RadiationStateSpace>(fit_radiation(device.hydro));
  long evaluations = 0;
  // each Tp's sea once, at Hs = 1 m (amplitudes scale with Hs)
  std::vector<std::shared_ptr<const IrregularPowerProblem::UnitSea>> seas(nt);
  std::vector<std::string> sea_error(nt);
#pragma omp parallel for schedule(dynamic)
  for (long j = 0; j < static_cast<long>(nt); ++j) {
    try {
      seas[static_cast<std::size_t>(j)] = IrregularPowerProblem::unit_sea(
          device, o.Tp[static_cast<std::size_t>(j)], o.irregular, fidelity);
    } catch (const std::exception& e) {
      sea_error[static_cast<std::size_t>(j)] = e.what();
    }
  }

#pragma omp parallel for schedule(dynamic) reduction(+ : evaluations)
  for (long k = 0; k < static_cast<long>(n); ++k) {
    const auto c = static_cast<std::size_t>(k);
    const double Hs = o.Hs[c / nt], Tp = o.Tp[c % nt];
    try {
      if (!sea_error[c % nt].empty()) throw std::runtime_error(sea_error[c % nt]);
      const IrregularPowerProblem p(device, fidelity, Hs, Tp, seas[c % nt], o.irregular, memory);
      Control u{o.C, device.pto.stiffness};
      ControlResponse r;
      if (o.damping == MatrixDamping::LinearOptimum) u.C = linear_optimal_damping(p.linear());
      if (o.damping == MatrixDamping::Optimise) {
        OptimiseOptions oo;
        oo.decades = o.optimise_decades;
        oo.scan_points = o.optimise_scan_points;
        ControlOptions co = control_options(p.linear(), o.control, oo);
        co.limits = o.device_limits
                        ? tighter(o.limits, device_limits(device.pto, p.linear().theta_eq))
                        : o.limits;
        ControlOptimum opt;
        if (p.frequency_domain() || !(o.search_record_periods > 0)) {
          seed_from_frequency_domain(p, co);  // stiffness at a time-domain level: no grid
          opt = optimise_control([&](const Control& x) { return p.evaluate(x); }, co);
          r = opt.r;
        } else {
          // start from the frequency-domain optimum of the same sea (linear level, B_q
          // dropped), search on the first search_record_periods of the record, and report the
          // whole record at the control found
          Device dl = device;
          dl.hydro.quadratic_damping = 0.0;
          IrregularOptions fo = o.irregular;
          fo.time_domain = false;
          const IrregularPowerProblem lin(dl, Fidelity::parse("linear"), Hs, Tp, seas[c % nt], fo);
          const ControlOptimum seed =
              optimise_control([&](const Control& x) { return lin.evaluate(x); }, co);
          co.start = seed.u;
          co.damping.centre = seed.u.C;
          co.damping.decades = o.search_decades;
          co.damping.scan_points = o.search_scan_points;
          co.coarse_scan = false;
          IrregularOptions so = o.irregular;
          so.record_periods = std::min(so.record_periods, o.search_record_periods);
          const IrregularPowerProblem search(device, fidelity, Hs, Tp, seas[c % nt], so, memory);
          opt = optimise_control([&](const Control& x) { return search.evaluate(x); }, co);
          r = p.evaluate(opt.u);
          evaluations += seed.evaluations + 1;
          opt.active = co.limits.active(r);
          opt.feasible = !(co.limits.violation(r) > 1e-3);
        }
        u = opt.u;
        evaluations += opt.evaluations;
        for (const auto& a : opt.active) m.active[c] += (m.active[c].empty() ? "" : "; ") + a;
        if (!opt.feasible) m.active[c] += " (INFEASIBLE)";
      } else {
        r = p.evaluate(u);
        evaluations += 1;
      }
      const double P = r.mean_power;
      const CaptureWidth cw = p.capture_width(P);
      m.P[c] = P;
      m.C[c] = u.C;
      m.K_pto[c] = u.K_pto;
      m.supplied_power[c] = r.supplied_power;
      m.cwr_deep[c] = cw.cwr_deep;
      m.cwr_finite[c] = cw.cwr_finite;
      m.incident_deep[c] = cw.incident_deep;
    } catch (const std::exception& e) {
      m.note[c] = e.what();
    }
  }
  m.evaluations = evaluations;
  return m;
}

std::vector<ScatterCell> read_scatter_table(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw input::InputError(fmt::format("{}: cannot open scatter table", file));
  std::vector<ScatterCell> cells;
  std::string line;
  int lineno = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line.rfind("Hs,Tp,hours", 0) != 0)
        throw input::InputError(
            fmt::format("{}:{}: expected the header 'Hs,Tp,hours'", file, lineno));
      header = true;
      continue;
    }
    std::stringstream ss(line);
    ScatterCell c{};
    char comma1 = 0, comma2 = 0;
    if (!(ss >> c.Hs >> comma1 >> c.Tp >> comma2 >> c.hours) || comma1 != ',' || comma2 != ',' ||
        !(c.Hs > 0) || !(c.Tp > 0) || !(c.hours >= 0))
      throw input::InputError(
          fmt::format("{}:{}: expected 'Hs,Tp,hours' with Hs > 0 m, Tp > 0 s, hours >= 0: '{}'",
                      file, lineno, line));
    cells.push_back(c);
  }
  if (!header) throw input::InputError(fmt::format("{}: empty scatter table", file));
  return cells;
}

namespace {
// index i with v[i] <= x <= v[i+1] (v increasing), and the fraction; false outside
bool bracket(const std::vector<double>& v, double x, std::size_t& i, double& f) {
  if (v.size() == 1) {
    i = 0;
    f = 0;
    return std::abs(x - v[0]) <= 1e-9 * std::abs(v[0]);
  }
  if (x < v.front() * (1 - 1e-12) || x > v.back() * (1 + 1e-12)) return false;
  i = std::min<std::size_t>(
      static_cast<std::size_t>(std::upper_bound(v.begin(), v.end(), x) - v.begin()), v.size() - 1);
  i = i == 0 ? 0 : i - 1;
  f = std::clamp((x - v[i]) / (v[i + 1] - v[i]), 0.0, 1.0);
  return true;
}
}  // namespace

AnnualEnergy annual_energy(const PowerMatrix& m, const std::vector<ScatterCell>& scatter) {
  AnnualEnergy a;
  for (const auto& c : scatter) {
    a.hours += c.hours;
    if (c.hours == 0) continue;
    std::size_t i = 0, j = 0;
    double fi = 0, fj = 0;
    if (!bracket(m.Hs, c.Hs, i, fi) || !bracket(m.Tp, c.Tp, j, fj))
      throw input::InputError(
          fmt::format("scatter cell Hs = {:g} m, Tp = {:g} s ({:g} h) is outside the power matrix",
                      c.Hs, c.Tp, c.hours));
    const std::size_t i1 = std::min(i + 1, m.Hs.size() - 1), j1 = std::min(j + 1, m.Tp.size() - 1);
    // bilinear; a zero weight never touches its (possibly empty) cell
    double p = 0;
    const double wts[4] = {(1 - fi) * (1 - fj), (1 - fi) * fj, fi * (1 - fj), fi * fj};
    const std::size_t cells[4][2] = {{i, j}, {i, j1}, {i1, j}, {i1, j1}};
    for (int q = 0; q < 4; ++q)
      if (wts[q] > 0) p += wts[q] * m.at(cells[q][0], cells[q][1]);
    if (!std::isfinite(p))
      throw input::InputError(fmt::format(
          "scatter cell Hs = {:g} m, Tp = {:g} s ({:g} h) falls on an empty power-matrix cell "
          "(past breaking?)",
          c.Hs, c.Tp, c.hours));
    a.energy_J += p * c.hours * 3600.0;
  }
  a.mean_power = a.hours > 0 ? a.energy_J / (a.hours * 3600.0) : 0.0;
  return a;
}

}  // namespace wec::rom
