#pragma once
// A synthetic device for unit tests: the 1:10 geometry with smooth, made-up hydrodynamic tables
// of realistic size (pitch about the hinge ≈ heave of the sphere centre times the arm).
#include <cmath>

#include "rom/device_file.hpp"

namespace wec::rom::testing {

inline Device synthetic_device() {
  Device d;
  d.geometry = geometry::DeviceGeometry::wavestar_1to10();
  d.water = {3.0, 1000.0, 9.81};
  d.source = "synthetic";
  const double arm2 = 2.55;  // (1.598 m)², lever of the heave coefficients
  const double m0 = 1000 * 2.0 / 3.0 * M_PI * 0.125;  // displaced mass of the hemisphere
  for (int i = 0; i <= 40; ++i) {
    const double w = 0.5 + 0.2 * i;                  // 0.5 .. 8.5 rad/s
    const double K = w * w * 0.5 / 9.81;             // ω² a / g
    const double Bn = 0.6 * K * std::exp(-0.9 * K);  // heave-like damping shape
    d.hydro.omega.push_back(w);
    d.hydro.added_inertia.push_back(arm2 * m0 * (0.45 + 0.35 / (1 + K * K)));
    d.hydro.radiation_damping.push_back(arm2 * m0 * w * Bn);
    const double b = arm2 * m0 * w * Bn;
    // Haskind-like amplitude; a phase lag that grows with ω
    d.hydro.excitation_amplitude.push_back(
        std::sqrt(2 * 1000 * std::pow(9.81, 3) * b / std::pow(w, 3)));
    d.hydro.excitation_phase.push_back(-0.3 * w);
  }
  d.hydro.added_inertia_inf = arm2 * m0 * 0.45;
  d.hydro.quadratic_damping = 0.0;
  return d;
}

}  // namespace wec::rom::testing

#include <sstream>
#include <string>

namespace wec::rom::testing {

// The synthetic device as device-file text; `replace` swaps one "key = value" line.
inline std::string synthetic_device_toml() {
  const Device d = synthetic_device();
  auto list = [](const std::vector<double>& v) {
    std::ostringstream s;
    s.precision(10);
    s << "[";
    for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
    return s.str() + "]";
  };
  auto vec = [](const Eigen::Vector3d& v) {
    std::ostringstream s;
    s.precision(10);
    s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
    return s.str();
  };
  const auto& g = d.geometry;
  std::ostringstream t;
  t.precision(10);
  t << "[device]\nshape = \"hemisphere-cylinder\"\nradius = " << g.radius
    << "\ncylinder_height = " << g.cylinder_height << "\nsphere_centre = " << vec(g.sphere_centre)
    << "\nhinge = " << vec(g.hinge) << "\nmass = " << g.mass << "\ncog = " << vec(g.cog)
    << "\ninertia_cog = " << g.inertia_cog << "\npto_fixed = " << vec(g.pto_fixed)
    << "\npto_arm = " << vec(g.pto_arm) << "\n\n[water]\ndepth = 3.0\ndensity = 1000.0\n"
    << "gravity = 9.81\n\n[pto]\nkind = \"linear\"\nstiffness = 0.0\n\n[hydrodynamics]\n"
    << "omega = " << list(d.hydro.omega) << "\nadded_inertia = " << list(d.hydro.added_inertia)
    << "\nadded_inertia_inf = " << d.hydro.added_inertia_inf
    << "\nradiation_damping = " << list(d.hydro.radiation_damping)
    << "\nexcitation_amplitude = " << list(d.hydro.excitation_amplitude)
    << "\nexcitation_phase = " << list(d.hydro.excitation_phase)
    << "\nquadratic_damping = 0.0\n\n[provenance]\ngenerated_by = "
       "\"tests/rom/synthetic_device.hpp\"\n";
  return t.str();
}

inline std::string replace_line(std::string text, const std::string& key, const std::string& line) {
  const auto at = text.find("\n" + key + " = ");
  if (at == std::string::npos) return text;
  const auto end = text.find('\n', at + 1);
  return text.replace(at + 1, end - at - 1, line);
}

}  // namespace wec::rom::testing
