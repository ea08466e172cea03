#pragma once
// Writes a calibrated device file in the ROM's format (docs/DEVICE.md): the starting device
// file's tables (device, water, pto, model) unchanged, a new [hydrodynamics] table with the
// identified coefficients, and [provenance] with the starting file's geometry/mass/PTO entries
// kept and every calibrated number group replaced by where it came from.
#include <map>
#include <string>
#include <vector>

namespace wec::calibration {

// The [hydrodynamics] table of a device file, in its units (pitch about the hinge).
struct HydrodynamicTable {
  std::vector<double> omega;                 // rad/s, strictly increasing
  std::vector<double> added_inertia;         // kg·m²
  double added_inertia_inf = 0.0;            // kg·m²
  std::vector<double> radiation_damping;     // N·m·s/rad
  std::vector<double> excitation_amplitude;  // N·m per m of wave amplitude
  std::vector<double> excitation_phase;      // rad
  double quadratic_damping = 0.0;            // N·m·s²/rad²
  double added_stiffness = 0.0;              // ΔK, N·m/rad (written only when not 0)
};

// The text of the new device file. `header` lines become leading comments. Throws
// CalibrationError when the base text is not TOML or has no [device] table, or the table's
// columns differ in length.
std::string device_file_text(const std::string& base_device_text, const HydrodynamicTable& table,
                             const std::map<std::string, std::string>& provenance,
                             const std::vector<std::string>& header);

// Writes `text` to `file` atomically (temporary file, then rename); creates parent folders.
void write_text_file(const std::string& file, const std::string& text);

}  // namespace wec::calibration
