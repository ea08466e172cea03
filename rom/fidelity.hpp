#pragma once
// Which terms of the pitch equation are evaluated. Named levels, cumulative:
//   linear                          linearised hydrostatics (K at θ_eq), constant I_a and B at ω
//   nonlinear-hydrostatics          exact M_hs(θ) of the real geometry in still water
//   +radiation-memory               I_∞ + state-space radiation memory fitted to B(ω)
//   +nonlinear-froude-krylov        M_hs(θ, η(t)) against the instantaneous incident surface
// Written as "nonlinear-hydrostatics+radiation-memory", "linear+radiation-memory", or a
// level alone with a leading '+' meaning "on top of nonlinear-hydrostatics".
#include <stdexcept>
#include <string>

namespace wec::rom {

struct Fidelity {
  bool nonlinear_hydrostatics = false;
  bool radiation_memory = false;
  bool nonlinear_froude_krylov = false;  // implies nonlinear_hydrostatics

  // Throws std::invalid_argument with the accepted names.
  static Fidelity parse(const std::string& text);
  std::string name() const;
};

}  // namespace wec::rom
