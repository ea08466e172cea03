#include "rom/fidelity.hpp"

#include <sstream>
#include <vector>

namespace wec::rom {

Fidelity Fidelity::parse(const std::string& text) {
  Fidelity f;
  std::vector<std::string> tokens;
  std::stringstream ss(text);
  for (std::string t; std::getline(ss, t, '+');) tokens.push_back(t);
  if (tokens.empty()) tokens.push_back("");
  // a leading '+' ("+radiation-memory") builds on nonlinear hydrostatics
  if (tokens.front().empty() && tokens.size() > 1) tokens.front() = "nonlinear-hydrostatics";
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string& t = tokens[i];
    if (i == 0 && t == "linear") continue;
    if (t == "nonlinear-hydrostatics")
      f.nonlinear_hydrostatics = true;
    else if (t == "radiation-memory")
      f.radiation_memory = true;
    else if (t == "nonlinear-froude-krylov")
      f.nonlinear_froude_krylov = f.nonlinear_hydrostatics = true;
    else
      throw std::invalid_argument("unknown fidelity '" + text +
                                  "': expected linear, nonlinear-hydrostatics, +radiation-memory, "
                                  "+nonlinear-froude-krylov (joined with '+')");
  }
  return f;
}

std::string Fidelity::name() const {
  std::string s = nonlinear_hydrostatics ? "nonlinear-hydrostatics" : "linear";
  if (radiation_memory) s += "+radiation-memory";
  if (nonlinear_froude_krylov) s += "+nonlinear-froude-krylov";
  return s;
}

}  // namespace wec::rom
