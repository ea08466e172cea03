#include "sph/geometry/shapes_from_scene.hpp"

#include <cmath>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "sph/bodies/motion_builder.hpp"
#include "sph/geometry/fill.hpp"
#include "sph/scene/float_device.hpp"
#include "sph/scene/scene_context.hpp"

namespace wec::sph {

using input::Range;
using input::Section;

const char* scene_shape_names() {
  return "'float', 'wedge', 'sphere', 'cylinder'";
}

namespace {
geometry::WedgeSection wedge_section(const Section& body, int dim) {
  geometry::WedgeSection w;
  const Eigen::Vector3d keel = scene_vector(body, "keel", dim);
  w.keel = Eigen::Vector2d(keel.x(), keel.z());
  w.deadrise = body.number("deadrise_deg", Range::open_closed(0.0, 89.0)) * M_PI / 180.0;
  w.breadth = body.number("breadth", Range::positive());
  w.side_height = body.number("side_height", 0.0, Range::non_negative());
  return w;
}
}  // namespace

geometry::ShapePtr build_scene_shape(const std::string& shape, const Section& body, int dim) {
  try {
    if (shape == "float") {
      // the pitching float of its device (sph/scene/float_device.hpp), and the arm to its hinge
      const geometry::DeviceGeometry d = float_device(body, dim);
      geometry::FloatBody f;
      f.radius = d.radius;
      f.cylinder_height = d.cylinder_height;
      f.sphere_centre = d.sphere_centre;
      f.hinge = d.hinge;
      f.arm_radius = body.number("arm_radius", 0.0, Range::non_negative());
      return geometry::float_body(f);
    }
    if (shape == "wedge") {
      const geometry::WedgeSection w = wedge_section(body, dim);
      if (dim == 2) return geometry::wedge(w);
      const double half = 0.5 * body.number("length", Range::positive());
      const double y = scene_vector(body, "keel", dim).y();
      return geometry::wedge(w, y - half, y + half);
    }
    if (shape == "sphere") {  // a disc in 2D
      return geometry::sphere(scene_vector(body, "centre", dim),
                              body.number("radius", Range::positive()));
    }
    if (shape == "cylinder") {  // axis end points; in 2D its section is a rectangle
      return geometry::cylinder(scene_vector(body, "end_a", dim), scene_vector(body, "end_b", dim),
                                body.number("radius", Range::positive()));
    }
  } catch (const geometry::ShapeError& e) {
    body.fail("shape", e.what());
  }
  return nullptr;
}

// How many lattice points a body's fill may visit per particle of the scene's budget: 1e9 (about
// a minute of sdf evaluations) at the default max_particles; the 1:10 float with its arm at
// dp 0.05 m visits 3.5e4 lattice points of its bounds (4.4e6 for particles = "surface").
constexpr double kFillPointsPerParticle = 200.0;

std::optional<BodyParticles> build_shape_particles(const std::string& shape, const Section& body,
                                                   const SceneContext& ctx) {
  auto solid = build_scene_shape(shape, body, ctx.dim);
  if (!solid) return std::nullopt;
  // DBC keeps the fluid about dp/2 off the outer particle layer, so a body filled to its true
  // surface acts as one dp/2 larger (2D float, dp 0.1 m: hydrostatic stiffness +14%, and +1.7%
  // with the hull inset by dp/2: docs/CALIBRATION.md); the inset fills the hull that much smaller
  // and cuts the fluid around that, so the fluid meets the true hull
  const double inset_dp = body.number("surface_inset_dp", 0.0, Range::closed(0.0, 2.0));
  solid = geometry::inset(solid, inset_dp * ctx.dp);
  // A hinged body released from theta0 starts in that pose (the fluid is cut around it), with
  // the particles of its theta = 0 pose turned rigidly: a body is one particle set whatever pose
  // a run starts it in. Filled in the turned pose, the 3D float at dp 0.2 m had 36 / 54 / 50
  // lattice particles at theta0 = 0 / 0.1 / 0.2 rad, and its rest angle moved with them
  // (docs/SCENES_BODIES.md).
  Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  const auto upright = solid;
  if (body.string("motion", "fixed") == "hinge") {
    const Section h = body.section("hinge");
    const double theta0 = h.number("theta0", 0.0);
    const Eigen::Vector3d axis =
        ctx.dim == 2 ? Eigen::Vector3d(0, -1, 0)
                     : scene_vector(h, "axis", 3, Eigen::Vector3d(0, -1, 0)).normalized();
    if (theta0 != 0.0) {
      pivot = device_point(h, "point", ctx.dim, device_of(body, ctx.dim),
                           &geometry::DeviceGeometry::hinge, "hinge");
      turn = Eigen::AngleAxisd(theta0, axis).toRotationMatrix();
      solid = geometry::rotated_about(solid, pivot, axis, theta0);
    }
  }
  // the fills visit every lattice point of the solid's bounds (the surface fill a lattice dp/5):
  // refuse a solid whose bounds would keep them busy for longer than the particle budget allows
  {
    const geometry::Aabb b = upright->bounds();
    const bool surface = body.string("particles", "lattice") == "surface";
    const double step = surface ? ctx.dp / 5.0 : ctx.dp;
    double points = 1.0;
    for (int d = 0; d < 3; ++d)
      if (ctx.dim == 3 || d != 1) points *= (b.hi[d] - b.lo[d]) / step + 1.0;
    if (!(points <= kFillPointsPerParticle * static_cast<double>(ctx.max_particles)))
      body.fail("shape",
                fmt::format("the solid's bounds span {:.3g} lattice points: the fill would "
                            "visit more than {:g} per particle of max_particles = {}",
                            points, kFillPointsPerParticle, ctx.max_particles));
  }
  const geometry::Lattice lattice = geometry::Lattice::centred(ctx.dim, ctx.dp);
  const long long layers =
      body.integer("layers", geometry::boundary_layers(ctx.h, ctx.dp), Range::closed(1, 100));
  std::vector<Eigen::Vector3d> points;
  const std::string placement = body.string("particles", "lattice");
  if (placement == "lattice" || placement == "surface") {
    points =
        placement == "lattice"
            ? geometry::fill_shell(*upright, lattice, static_cast<double>(layers) * ctx.dp)
            : geometry::fill_surface_layers(*upright, ctx.dim, ctx.dp, static_cast<int>(layers));
    for (auto& q : points) q = turn * (q - pivot) + pivot;
  } else if (placement == "sides") {
    // layers parallel to the sides of a 2D polygonal section (the wedge) instead of a staircase
    if (shape != "wedge" || ctx.dim != 2)
      body.fail("particles", "'sides' is implemented for the 2D wedge only");
    if (inset_dp != 0.0)
      body.fail("surface_inset_dp", "is implemented for particles = 'lattice' only");
    if (body.string("motion", "fixed") == "hinge")
      body.fail("particles", "'sides' is not implemented for a hinged body");
    try {
      const auto outline = wedge_section(body, ctx.dim).outline();
      for (const auto& q :
           geometry::convex_polygon_layers(outline, ctx.dp, static_cast<int>(layers)))
        points.emplace_back(q.x(), 0.0, q.y());
    } catch (const geometry::ShapeError& e) {
      body.fail("particles", e.what());
    }
  } else {
    body.fail("particles", "must be 'lattice', 'surface' or 'sides'");
  }
  if (points.empty()) body.fail("shape", "the solid holds no particle at this dp");
  BodyParticles out;
  const geometry::Aabb b = solid->bounds();
  for (const auto& p : points) {
    out.position.push_back(p.x());
    if (ctx.dim == 3) out.position.push_back(p.y());
    out.position.push_back(p.z());
  }
  const Eigen::Vector3d lo = b.lo, hi = b.hi;
  out.solid_lower = {lo.x(), ctx.dim == 3 ? lo.y() : lo.z(), lo.z()};
  out.solid_upper = {hi.x(), ctx.dim == 3 ? hi.y() : hi.z(), hi.z()};
  out.check_fluid_overlap = false;  // the fluid is cut around the solid instead
  out.solid = solid;
  return out;
}

}  // namespace wec::sph
