#include "calibration/rom_decay_simulator.hpp"

#include <cmath>

#include <fmt/format.h>

#include "calibration/calibration_error.hpp"
#include "rom/cvode_integrator.hpp"
#include "rom/pitch_model.hpp"

namespace wec::calibration {

DecaySimulator rom_decay_simulator(const rom::Device& device) {
  // the float alone: no PTO, no end stops, hydrodynamics replaced per call
  rom::Device still = device;
  still.pto = rom::PtoSpec{};
  return [still](const PitchDecayParameters& p, double theta0, double omega0,
                 std::span<const double> t) {
    rom::Device d = still;
    d.hydro.omega = {0.1, 100.0};
    d.hydro.added_inertia = {p.added_inertia, p.added_inertia};
    d.hydro.added_inertia_inf = p.added_inertia;
    d.hydro.radiation_damping = {p.linear_damping, p.linear_damping};
    d.hydro.excitation_amplitude = {0.0, 0.0};
    d.hydro.excitation_phase = {0.0, 0.0};
    d.hydro.quadratic_damping = p.quadratic_damping;
    if (!(d.geometry.inertia_about_hinge() + p.added_inertia > 0.0))
      throw CalibrationError("ROM decay: total inertia not positive");
    const rom::PitchModel model(d, rom::Fidelity::parse("nonlinear-hydrostatics"),
                                rom::Excitation::regular(d.hydro, 0.0, 2.0, 0.0));
    rom::Tolerances tol;
    tol.rtol = 1e-9;
    tol.atol = 1e-11;
    rom::CvodeIntegrator cvode(model, tol);
    std::vector<double> y = model.initial_state();
    y[0] = theta0;
    y[1] = omega0;
    std::vector<double> out(t.size());
    if (t.empty()) return out;
    try {
      cvode.start(t.front(), y);
      out[0] = theta0;
      for (std::size_t i = 1; i < t.size(); ++i) {
        cvode.advance(t[i]);
        out[i] = cvode.state()[0];
      }
    } catch (const rom::IntegrationError& e) {
      throw CalibrationError(fmt::format("ROM decay: {}", e.what()));
    }
    return out;
  };
}

}  // namespace wec::calibration
