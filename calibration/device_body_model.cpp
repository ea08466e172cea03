#include "calibration/device_body_model.hpp"

#include "calibration/rom_decay_simulator.hpp"
#include "calibration/tabulated_function.hpp"
#include "common/waves/wave_theory.hpp"
#include "rom/hydrostatics.hpp"

namespace wec::calibration {

BodyModel body_model_of(const rom::Device& device) {
  auto hs = std::make_shared<const rom::Hydrostatics>(device.geometry, device.water.density,
                                                      device.water.gravity);
  BodyModel b;
  b.inertia = device.geometry.inertia_about_hinge();
  // tabulated within ±0.8 rad of equilibrium (fits call it millions of times), exact beyond
  const double eq = hs->equilibrium_angle();
  b.hydrostatic_moment =
      TabulatedFunction([hs](double theta) { return hs->moment(theta); }, eq - 0.8, eq + 0.8, 3201);
  b.wavenumber = [depth = device.water.depth, g = device.water.gravity](double omega) {
    return wec::waves::wavenumber(omega, depth, g);
  };
  b.decay_simulator_for = [device](double added_stiffness) {
    rom::Device d = device;
    d.hydro.added_stiffness = added_stiffness;  // the calibration's, not the starting file's
    return rom_decay_simulator(d);
  };
  return b;
}

}  // namespace wec::calibration
