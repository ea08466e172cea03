#pragma once
// [[bodies]] motion = "prescribed" | "hinge" | "slider" | "free": builds the rigid motion from
// the body's keys (docs/SCENES_BODIES.md). Points and directions have `dim`
// components ((x, z) in 2D). Returns nullptr for a motion name it does not know.
#include <memory>
#include <string>

#include <Eigen/Dense>

#include "common/input/parameter_dictionary.hpp"
#include "sph/bodies/body_motion.hpp"

namespace wec::sph {

struct SceneContext;

std::unique_ptr<BodyMotion> build_rigid_motion(const std::string& motion,
                                               const input::Section& body, const SceneContext& ctx);
// The names build_rigid_motion knows.
const char* rigid_motion_names();

// A point or direction of `dim` components as a 3-vector ((x, z) -> (x, 0, z) in 2D).
Eigen::Vector3d scene_vector(const input::Section& s, const std::string& key, int dim);
Eigen::Vector3d scene_vector(const input::Section& s, const std::string& key, int dim,
                             const Eigen::Vector3d& fallback);

}  // namespace wec::sph
