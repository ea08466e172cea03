#pragma once
// Radiation moment on the float. Two models:
//  - constant: added inertia I_a(ω) and linear damping B(ω) at one frequency (the wave's);
//  - memory: I_∞ θ'' + ∫ K(t−τ) θ'(τ) dτ with K(s) ≈ Σ_j c_j s / (s² + 2ζ_j Ω_j s + Ω_j²),
//    a sum of second-order sections with Ω_j > 0, ζ_j > 0 (poles in the left half plane, so
//    stable by construction) whose real part is fitted to the B(ω) table.
#include <string>
#include <vector>

#include "rom/device_file.hpp"

namespace wec::rom {

struct ConstantRadiation {
  double added_inertia;  // kg·m²
  double damping;        // N·m·s/rad
  static ConstantRadiation at(const HydroTables& tables, double omega) {
    return {tables.added_inertia_at(omega), tables.damping_at(omega)};
  }
};

struct RadiationSection {
  double gain;   // c_j, N·m·s/rad
  double omega;  // Ω_j, rad/s
  double zeta;   // ζ_j
};

struct RadiationStateSpace {
  std::vector<RadiationSection> sections;  // two states each: x1' = x2, x2' = u − Ω²x1 − 2ζΩx2
  double max_error = 0.0;                  // max |B_fit − B| over the table / max B
  double max_rel_error = 0.0;              // max |B_fit − B| / B where B >= 10% of max B
  double rms_error = 0.0;                  // RMS |B_fit − B| / max B

  std::size_t states() const { return 2 * sections.size(); }
  double damping(double w) const;           // Re K(iω) = fitted B(ω)
  double added_inertia(double w) const;     // Im K(iω)/ω = fitted I_a(ω) − I_∞
  double impulse_response(double t) const;  // K(t), N·m·s/rad per s
  std::string describe() const;
};

// Fits with 1..max_sections sections, stopping at the first whose max_error <= target.
RadiationStateSpace fit_radiation(const HydroTables& tables, int max_sections = 6,
                                  double target = 0.02);

}  // namespace wec::rom
