#pragma once
// The pitching float of a scene ([[bodies]] shape = "float") is a device: its hull, hinge, mass,
// CoG, pitch inertia and PTO points are the [device] table of a device file, read by the reader
// the ROM uses (geometry::DeviceGeometry::from_section), so SPH and ROM cannot describe two
// different floats (docs/SCENES_BODIES.md). The body gives either
//   device = "wavestar_1to10.linear-theory.toml"   a device file, relative to the scene file, or
//   [bodies.device]                                 the same keys in the scene (shape, radius,
//                                                   cylinder_height, sphere_centre, hinge, mass,
//                                                   cog, inertia_cog, pto_fixed, pto_arm)
// and none of the body keys that would say the same numbers again.
#include <optional>
#include <string>

#include <Eigen/Dense>

#include "common/geometry/device_geometry.hpp"
#include "common/input/parameter_dictionary.hpp"

namespace wec::sph {

// The float's device; refuses (InputError at the key) a body without one, a body key that repeats
// one of its numbers (radius, ..., mass, cog, inertia; the old `arm_hinge`), a device file that
// cannot be read, and a device of the other dimension than the scene's.
geometry::DeviceGeometry float_device(const input::Section& body, int dim);
// The device of a float body; nullopt for a body of another shape.
std::optional<geometry::DeviceGeometry> device_of(const input::Section& body, int dim);

// A point of a motion's table `s` (`[bodies.hinge] point`, a prescribed rotation's `point`, the
// PTO's `support` and `arm_point`) that the float's device owns: the device's `owned` point, the
// key refused when `s` gives it too; without a device, the key of `dim` components.
// (e.g. device_point(hinge, "point", dim, device, &geometry::DeviceGeometry::hinge, "hinge"))
Eigen::Vector3d device_point(const input::Section& s, const std::string& key, int dim,
                             const std::optional<geometry::DeviceGeometry>& device,
                             Eigen::Vector3d geometry::DeviceGeometry::*owned,
                             const std::string& device_key);

// A scene's text with each float's `device = "FILE"` replaced, on its own line, by FILE's
// [device] table written inline (`device = { radius = 0.5, ... }  # device file FILE`): the text
// `wec run` stores in run.h5 and a calibration's derived scenes hold, so that a run records the
// numbers it was made with, resumes and is compared for reuse without the device file, and
// derived scenes written elsewhere need no path. Every other line and column stays as it is, so
// the reader's messages locate the scene's own keys as in the file. A device that does not read
// is left as it is, for the scene reader to refuse at its key. `file` names the scene (the base
// of a relative device path).
std::string with_device_files_inline(const std::string& text, const std::string& file);

}  // namespace wec::sph
