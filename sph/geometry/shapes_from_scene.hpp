#pragma once
// [[bodies]] shape = "float" | "wedge" | "sphere" | "cylinder": the solid from the body's keys
// and its boundary particles on the dp lattice (docs/SCENES_BODIES.md). The particles fill
// `layers` lattice layers under the surface (default: enough to cover the kernel support 2h).
#include <optional>
#include <string>

#include "common/input/parameter_dictionary.hpp"
#include "sph/geometry/shapes.hpp"

namespace wec::sph {

struct SceneContext;
struct BodyParticles;

// nullptr if `shape` is not one of these names.
geometry::ShapePtr build_scene_shape(const std::string& shape, const input::Section& body, int dim);
std::optional<BodyParticles> build_shape_particles(const std::string& shape,
                                                   const input::Section& body,
                                                   const SceneContext& ctx);
const char* scene_shape_names();

}  // namespace wec::sph
