// [[bodies]]: shapes and motions by name. Add a branch to extend; see scene_context.hpp.
#include <cmath>

#include <fmt/format.h>

#include "sph/bodies/motion_builder.hpp"
#include "sph/geometry/shapes_from_scene.hpp"
#include "sph/scene/scene_context.hpp"

namespace wec::sph {

double SceneContext::mass() const {
  return eos.rho0 * std::pow(dp, dim);
}

BodyParticles build_body_particles(const std::string& shape, const input::Section& body,
                                   const SceneContext& ctx) {
  BodyParticles out;
  const std::size_t dim = static_cast<std::size_t>(ctx.dim);
  if (shape == "box") {
    // a solid box filled with boundary particles on the dp lattice, its faces at lower/upper
    const auto lo = body.numbers("lower", dim);
    const auto hi = body.numbers("upper", dim);
    std::array<long long, 3> count{1, 1, 1};
    double points = 1.0;
    for (std::size_t d = 0; d < dim; ++d) {
      if (!(hi[d] > lo[d])) body.fail("upper", "must be above 'lower' in every coordinate");
      points *= std::max(1.0, std::round((hi[d] - lo[d]) / ctx.dp));
      if (!(points <= static_cast<double>(ctx.max_particles)))
        body.fail("upper", fmt::format("the box holds more than max_particles = {} particles",
                                       ctx.max_particles));
      count[d] = std::max(1LL, std::llround((hi[d] - lo[d]) / ctx.dp));
      out.solid_lower[d] = lo[d];
      out.solid_upper[d] = hi[d];
    }
    for (long long k = 0; k < count[2]; ++k)
      for (long long j = 0; j < count[1]; ++j)
        for (long long i = 0; i < count[0]; ++i) {
          const long long idx[3] = {i, j, k};
          for (std::size_t d = 0; d < dim; ++d)
            out.position.push_back(lo[d] + (idx[d] + 0.5) * (hi[d] - lo[d]) / count[d]);
        }
    return out;
  }
  if (auto particles = build_shape_particles(shape, body, ctx)) return std::move(*particles);
  body.fail("shape",
            fmt::format("unknown shape '{}' (known: 'box', {})", shape, scene_shape_names()));
}

std::unique_ptr<BodyMotion> build_body_motion(const std::string& motion, const input::Section& body,
                                              const SceneContext& ctx) {
  if (motion == "fixed") return std::make_unique<FixedMotion>();
  if (auto m = build_rigid_motion(motion, body, ctx)) return m;
  body.fail("motion",
            fmt::format("unknown motion '{}' (known: 'fixed', {})", motion, rigid_motion_names()));
}

}  // namespace wec::sph
