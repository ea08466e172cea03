#pragma once
// The device file (TOML): geometry ([device], read by geometry::DeviceGeometry), water, PTO,
// hydrodynamic coefficients over ω, the model fidelity and the provenance of every number.
// Every key is documented in docs/DEVICE.md.
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/geometry/device_geometry.hpp"
#include "common/input/parameter_dictionary.hpp"

namespace wec::rom {

struct Water {
  double depth = 3.0;  // m; +inf = deep water
  double density = 1000.0;
  double gravity = 9.81;
};

enum class PtoKind { Linear, Rotary };

struct PtoSpec {
  PtoKind kind = PtoKind::Linear;  // linear cylinder (C in N·s/m) or rotary (C in N·m·s/rad)
  double stiffness = 0.0;          // N·m/rad about the equilibrium angle
  std::optional<std::array<double, 2>> end_stops;  // [θmin, θmax], rad, absolute θ
  double end_stop_stiffness = 0.0;                 // N·m/rad beyond a stop; 0 = automatic
  double end_stop_damping = 0.0;                   // N·m·s/rad beyond a stop (0: elastic)
  // limits the optimiser respects (rom/control.hpp); the end stops limit the pitch excursion
  std::optional<double> max_force;   // N on the cylinder (rotary: N·m)
  std::optional<double> max_stroke;  // m about θ_eq (rotary: rad)
};

// Linear hydrodynamic coefficients for pitch about the hinge, tabulated over ω.
struct HydroTables {
  std::vector<double> omega;                 // rad/s, strictly increasing
  std::vector<double> added_inertia;         // I_a(ω), kg·m²
  double added_inertia_inf = 0.0;            // I_∞, kg·m²
  std::vector<double> radiation_damping;     // B(ω), N·m·s/rad
  std::vector<double> excitation_amplitude;  // |X(ω)|, N·m per metre of wave amplitude
  std::vector<double> excitation_phase;      // rad
  double quadratic_damping = 0.0;            // B_q, N·m·s²/rad²
  // ΔK, N·m/rad: a restoring moment −ΔK (θ − θ_eq) beyond the body's hydrostatics. 0 for a
  // linear-theory file; an SPH calibration puts here the frequency-independent part of the
  // forced-motion impedance that the particle float shows (docs/CALIBRATION.md)
  double added_stiffness = 0.0;

  // Linear interpolation; outside the table the end value (clamped).
  double interpolate(const std::vector<double>& table, double w) const;
  double added_inertia_at(double w) const { return interpolate(added_inertia, w); }
  double damping_at(double w) const { return interpolate(radiation_damping, w); }
  double excitation_amplitude_at(double w) const;  // tapers linearly to 0 outside the table
  double excitation_phase_at(double w) const { return interpolate(excitation_phase, w); }
  bool covers(double w) const { return w >= omega.front() && w <= omega.back(); }
};

struct Device {
  geometry::DeviceGeometry geometry;
  Water water;
  PtoSpec pto;
  HydroTables hydro;
  std::string fidelity = "nonlinear-hydrostatics";  // default model level ([model] fidelity)
  std::map<std::string, std::string> provenance;
  std::string source;  // file name, or "synthetic"

  // Froude scaling by length factor s: lengths and depth ×s, mass ×s³, inertias ×s⁵,
  // ω ×s^-1/2, B ×s^4.5, |X| ×s³, B_q ×s⁵, ΔK and PTO stiffness ×s⁴ (angles unchanged).
  Device scaled(double s) const;
  double diameter() const { return 2.0 * geometry.radius; }
};

// Reads a device file; `overrides` are --set KEY=VALUE assignments applied before reading.
// Throws wec::input::InputError naming file:line:col and the key.
Device read_device_file(const std::string& file, const std::vector<std::string>& overrides = {});
Device read_device(wec::input::Dictionary& dictionary);

}  // namespace wec::rom
