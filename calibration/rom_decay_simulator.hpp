#pragma once
// The ROM's own pitch model (rom::PitchModel, nonlinear hydrostatics, constant radiation
// coefficients, no waves, no PTO) integrated by its CVODE integrator, as the free-decay fit's
// simulator: so the fit identifies exactly the I_a, B and B_q that the ROM then integrates.
#include "calibration/free_decay_fit.hpp"
#include "rom/device_file.hpp"

namespace wec::calibration {

// `device`: geometry, mass and water of the float (its hydrodynamic tables and PTO are ignored).
DecaySimulator rom_decay_simulator(const rom::Device& device);

}  // namespace wec::calibration
