#pragma once
// What the calibration needs of a device, taken from a ROM device file: the body inertia about
// the hinge, the ROM's exact hydrostatics (so the fits identify exactly what the ROM adds to
// them; tabulated, see tabulated_function.hpp), the dispersion relation at the water depth and
// the ROM's CVODE pitch model as the free-decay simulator.
#include <memory>

#include "calibration/calibrate.hpp"
#include "rom/device_file.hpp"

namespace wec::calibration {

BodyModel body_model_of(const rom::Device& device);

}  // namespace wec::calibration
