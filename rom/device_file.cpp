#include "rom/device_file.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "rom/fidelity.hpp"

namespace wec::rom {

using wec::input::Range;
using wec::input::Section;

double HydroTables::interpolate(const std::vector<double>& table, double w) const {
  if (w <= omega.front()) return table.front();
  if (w >= omega.back()) return table.back();
  const auto it = std::upper_bound(omega.begin(), omega.end(), w);
  const std::size_t i = static_cast<std::size_t>(it - omega.begin()) - 1;
  const double f = (w - omega[i]) / (omega[i + 1] - omega[i]);
  return table[i] + f * (table[i + 1] - table[i]);
}

double HydroTables::excitation_amplitude_at(double w) const {
  // outside the band: linear taper to zero over one band-end spacing, so irregular components
  // beyond the table neither vanish abruptly nor get the end value for ever
  if (covers(w)) return interpolate(excitation_amplitude, w);
  const std::size_t n = omega.size();
  const double span = w < omega.front() ? omega[1] - omega[0] : omega[n - 1] - omega[n - 2];
  const double dist = w < omega.front() ? omega.front() - w : w - omega.back();
  const double edge =
      w < omega.front() ? excitation_amplitude.front() : excitation_amplitude.back();
  return edge * std::max(0.0, 1.0 - dist / span);
}

Device Device::scaled(double s) const {
  Device d = *this;
  d.geometry = geometry.scaled(s);
  d.water.depth *= s;
  auto scale = [](std::vector<double>& v, double f) {
    for (double& x : v) x *= f;
  };
  scale(d.hydro.omega, 1.0 / std::sqrt(s));
  scale(d.hydro.added_inertia, std::pow(s, 5));
  d.hydro.added_inertia_inf *= std::pow(s, 5);
  scale(d.hydro.radiation_damping, std::pow(s, 4.5));
  scale(d.hydro.excitation_amplitude, std::pow(s, 3));
  d.hydro.quadratic_damping *= std::pow(s, 5);
  d.hydro.added_stiffness *= std::pow(s, 4);
  d.pto.stiffness *= std::pow(s, 4);
  d.pto.end_stop_stiffness *= std::pow(s, 4);
  d.pto.end_stop_damping *= std::pow(s, 4.5);
  const bool rotary = d.pto.kind == PtoKind::Rotary;  // limits: N·m ×s⁴ and rad, else N ×s³, m ×s
  if (d.pto.max_force) *d.pto.max_force *= std::pow(s, rotary ? 4 : 3);
  if (d.pto.max_stroke && !rotary) *d.pto.max_stroke *= s;
  d.source = fmt::format("{} (Froude-scaled x{:g})", source, s);
  return d;
}

namespace {

// Reads a table over ω with the same length as the ω table, each value in `range`.
std::vector<double> read_table(const Section& s, const std::string& key, std::size_t n,
                               Range range) {
  const auto v = s.numbers(key, 0, range);
  if (v.size() != n) s.fail(key, fmt::format("has {} values, the omega table has {}", v.size(), n));
  return v;
}

HydroTables read_hydro(const Section& s) {
  HydroTables h;
  h.omega = s.numbers("omega", 0, Range::positive());
  if (h.omega.size() < 2) s.fail("omega", "needs at least 2 frequencies");
  for (std::size_t i = 1; i < h.omega.size(); ++i)
    if (!(h.omega[i] > h.omega[i - 1]))
      s.fail("omega", fmt::format("must be strictly increasing: value {} ({:g}) <= value {} ({:g})",
                                  i + 1, h.omega[i], i, h.omega[i - 1]));
  const std::size_t n = h.omega.size();
  h.added_inertia = read_table(s, "added_inertia", n, Range{});
  h.added_inertia_inf = s.number("added_inertia_inf", Range::non_negative());
  h.radiation_damping = read_table(s, "radiation_damping", n, Range::non_negative());
  h.excitation_amplitude = read_table(s, "excitation_amplitude", n, Range::non_negative());
  h.excitation_phase = read_table(s, "excitation_phase", n, Range{});
  h.quadratic_damping = s.number("quadratic_damping", 0.0, Range::non_negative());
  h.added_stiffness = s.number("added_stiffness", 0.0, Range{});
  return h;
}

PtoSpec read_pto(const Section& s) {
  PtoSpec p;
  p.kind = s.choice("kind", {"linear", "rotary"}, "linear") == "rotary" ? PtoKind::Rotary
                                                                        : PtoKind::Linear;
  p.stiffness = s.number("stiffness", 0.0, Range{});
  if (auto stops = s.numbers_if("end_stops", 2, Range::closed(-3.2, 3.2))) {
    if (!((*stops)[0] < (*stops)[1]))
      s.fail("end_stops", "needs [theta_min, theta_max] with theta_min < theta_max");
    p.end_stops = std::array<double, 2>{(*stops)[0], (*stops)[1]};
  }
  p.end_stop_stiffness = s.number("end_stop_stiffness", 0.0, Range::non_negative());
  p.end_stop_damping = s.number("end_stop_damping", 0.0, Range::non_negative());
  if (s.has("max_force")) p.max_force = s.number("max_force", Range::positive());
  if (s.has("max_stroke")) p.max_stroke = s.number("max_stroke", Range::positive());
  return p;
}

}  // namespace

Device read_device(wec::input::Dictionary& dictionary) {
  Section root = dictionary.root();
  Device d;
  d.source = dictionary.name();
  // [device]: check mass and inertia here too, so the error names the key whatever the
  // geometry reader does with them
  const Section dev = root.section("device");
  dev.number("mass", Range::positive());
  dev.number("inertia_cog", Range::positive());
  d.geometry = geometry::DeviceGeometry::from_section(dev);

  if (auto w = root.section_if("water")) {
    d.water.depth = w->number("depth", 3.0, Range::positive());
    d.water.density = w->number("density", 1000.0, Range::positive());
    d.water.gravity = w->number("gravity", 9.81, Range::positive());
  }
  if (auto p = root.section_if("pto")) d.pto = read_pto(*p);
  d.hydro = read_hydro(root.section("hydrodynamics"));
  if (auto m = root.section_if("model")) {
    d.fidelity = m->string("fidelity", d.fidelity);
    try {
      d.fidelity = Fidelity::parse(d.fidelity).name();
    } catch (const std::invalid_argument& e) {
      m->fail("fidelity", e.what());
    }
  }
  if (auto prov = root.section_if("provenance"))
    for (const auto& key : prov->keys()) d.provenance[key] = prov->string(key);
  dictionary.check_all_used();
  return d;
}

Device read_device_file(const std::string& file, const std::vector<std::string>& overrides) {
  auto dict = wec::input::Dictionary::from_file(file);
  for (const auto& o : overrides) dict->set(o);
  return read_device(*dict);
}

}  // namespace wec::rom
