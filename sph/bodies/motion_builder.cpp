#include "sph/bodies/motion_builder.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "common/waves/wave_theory.hpp"
#include "sph/bodies/free_motion.hpp"
#include "sph/bodies/hinge_motion.hpp"
#include "sph/bodies/prescribed_motion.hpp"
#include "sph/bodies/rigid_body_motion.hpp"
#include "sph/bodies/slider_motion.hpp"
#include "sph/scene/float_device.hpp"
#include "sph/scene/scene_context.hpp"
#include "sph/waves/piston_wavemaker.hpp"

namespace wec::sph {

using input::Range;
using input::Section;

Eigen::Vector3d scene_vector(const Section& s, const std::string& key, int dim) {
  const auto v = s.numbers(key, static_cast<std::size_t>(dim));
  return dim == 2 ? Eigen::Vector3d(v[0], 0.0, v[1]) : Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Vector3d scene_vector(const Section& s, const std::string& key, int dim,
                             const Eigen::Vector3d& fallback) {
  return s.has(key) ? scene_vector(s, key, dim) : fallback;
}

const char* rigid_motion_names() {
  return "'prescribed', 'hinge', 'slider', 'free'";
}

namespace {

// In 2D a rotation is about y, θ > 0 counter-clockwise in the (x, z) plane (lifts a float that
// lies down-wave of its hinge): the axis is −y. In 3D the scene gives the axis (default −y).
Eigen::Vector3d rotation_axis(const Section& s, int dim) {
  const Eigen::Vector3d minus_y(0, -1, 0);
  if (dim == 2) return minus_y;
  const Eigen::Vector3d a = scene_vector(s, "axis", 3, minus_y);
  // (a norm that overflows to inf would normalise to zero)
  if (!(a.norm() > 0.0) || !std::isfinite(a.norm())) s.fail("axis", "must be a non-zero vector");
  return a.normalized();
}

Eigen::Vector3d direction(const Section& s, const std::string& key, int dim,
                          const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d d = scene_vector(s, key, dim, fallback);
  if (!(d.norm() > 0.0) || !std::isfinite(d.norm())) s.fail(key, "must be a non-zero vector");
  return d.normalized();
}

// With a symmetry plane y = y0 (SceneContext::symmetry_y) a moving body must stay symmetric
// about it: rotations about axes along y, translations in planes of constant y, and a CoG on
// the plane. The solver gives it the whole body's load (no y force, a moment along y only).
struct SymmetryCheck {
  std::optional<double> y0;
  static constexpr double kTol = 1e-9;
  void rotation_axis(const Section& s, const char* key, const Eigen::Vector3d& axis) const {
    if (y0 && (std::abs(axis.x()) > kTol || std::abs(axis.z()) > kTol))
      s.fail(key, "must be along y: the body must stay symmetric about the symmetry plane");
  }
  void in_plane(const Section& s, const char* key, const Eigen::Vector3d& v) const {
    if (y0 && std::abs(v.y()) > kTol)
      s.fail(key,
             "must have no y component: the body must stay symmetric about the symmetry "
             "plane");
  }
  void on_plane(const Section& s, const char* key, const Eigen::Vector3d& point) const {
    if (y0 && std::abs(point.y() - *y0) > kTol * std::max(1.0, std::abs(*y0)))
      s.fail(key, fmt::format("must lie on the symmetry plane y = {:.6g} m (a body symmetric "
                              "about it has its CoG there)",
                              *y0));
  }
};

// optional: prescribed bodies (mass only enters the holding load); a slider needs no inertia.
// A float's are its device's: mass, CoG and the pitch inertia about the CoG (about every axis).
MassProperties mass_properties(const Section& body, const SceneContext& ctx, bool optional,
                               bool need_inertia = true) {
  MassProperties m;
  if (const auto device = device_of(body, ctx.dim)) {
    m.mass = device->mass;
    m.cog = device->cog;
    m.inertia = Eigen::Matrix3d::Identity() * device->inertia_cog;
    return m;
  }
  m.mass = optional ? body.number("mass", 0.0, Range::non_negative())
                    : body.number("mass", Range::positive());
  m.cog = optional ? scene_vector(body, "cog", ctx.dim, Eigen::Vector3d::Zero())
                   : scene_vector(body, "cog", ctx.dim);
  if (ctx.dim == 3 && body.has("inertia_diagonal")) {
    const auto d = body.numbers("inertia_diagonal", 3, Range::positive());
    m.inertia = Eigen::Vector3d(d[0], d[1], d[2]).asDiagonal();
  } else {
    const double i = optional || !need_inertia ? body.number("inertia", 0.0, Range::non_negative())
                                               : body.number("inertia", Range::positive());
    m.inertia = Eigen::Matrix3d::Identity() * i;
  }
  return m;
}

Eigen::Vector3d gravity_of(const SceneContext& ctx) {
  const auto& g = ctx.gravity;
  return ctx.dim == 2 ? Eigen::Vector3d(g[0], 0.0, g[1]) : Eigen::Vector3d(g[0], g[1], g[2]);
}

Ramp::Kind ramp_kind(const Section& s) {
  return Ramp::parse(s.choice("ramp", {"cosine", "linear"}, "cosine"));
}

std::shared_ptr<const MotionLaw> motion_law(const Section& s) {
  const std::string law = s.choice("law", {"sine", "table", "piston"}, "sine");
  if (law == "sine") {
    const double period = s.number("period", Range::positive());
    const Harmonic h{s.number("amplitude"), 1, s.number("phase", 0.0)};
    return std::make_shared<RampedHarmonics>(
        2.0 * M_PI / period, std::vector<Harmonic>{h},
        Ramp{ramp_kind(s), s.number("ramp_time", 0.0, Range::non_negative())},
        s.number("start", 0.0, Range::non_negative()));
  }
  if (law == "table") {
    const auto t = s.numbers("time");
    const auto v = s.numbers("value");
    if (t.size() != v.size()) s.fail("value", "must have as many entries as 'time'");
    const auto interpolation =
        s.choice("interpolation", {"spline", "monotone"}, "spline") == "monotone"
            ? TabulatedLaw::Interpolation::monotone
            : TabulatedLaw::Interpolation::spline;
    try {
      return std::make_shared<TabulatedLaw>(t, v, interpolation);
    } catch (const MotionError& e) {
      s.fail("time", e.what());
    }
  }
  // the spec's own values are the defaults (tools that predict the wave read them there too)
  waves::PistonWavemakerSpec p;
  p.H = s.number("H", Range::positive());
  p.T = s.number("T", Range::positive());
  p.depth = s.number("depth", Range::positive());
  p.phase = s.number("phase", p.phase);
  p.second_order = s.boolean("second_order", p.second_order);
  p.ramp_periods = s.number("ramp_periods", p.ramp_periods, Range::non_negative());
  p.ramp = ramp_kind(s);
  p.start = s.number("start", p.start, Range::non_negative());
  p.allow_breaking = s.boolean("allow_breaking", p.allow_breaking);
  try {
    return waves::piston_paddle_law(p);
  } catch (const waves::WaveError& e) {
    s.fail("H", e.what());
  }
}

PtoSpec pto_spec(const std::optional<Section>& s, int dim,
                 const std::optional<geometry::DeviceGeometry>& device) {
  PtoSpec p;
  if (!s) return p;
  const std::string kind = s->choice("kind", {"linear", "rotary", "none"}, "linear");
  p.kind = kind == "linear"   ? PtoSpec::Kind::Linear
           : kind == "rotary" ? PtoSpec::Kind::Rotary
                              : PtoSpec::Kind::None;
  p.damping = s->number("C", 0.0, Range::non_negative());
  if (p.kind == PtoSpec::Kind::Linear) {
    p.support =
        device_point(*s, "support", dim, device, &geometry::DeviceGeometry::pto_fixed, "pto_fixed");
    p.arm_point =
        device_point(*s, "arm_point", dim, device, &geometry::DeviceGeometry::pto_arm, "pto_arm");
  }
  p.stiffness = s->number("stiffness", 0.0, Range::non_negative());
  p.stiffness_angle = s->number("stiffness_angle", 0.0);
  if (auto stops = s->numbers_if("end_stops", 2)) {
    if (!((*stops)[0] < (*stops)[1]))
      s->fail("end_stops", "needs [theta_min, theta_max], min < max");
    // required: the ROM's automatic value (100 x the hydrostatic stiffness) is not known here
    p.end_stops = pto::EndStops{{(*stops)[0], (*stops)[1]},
                                s->number("end_stop_stiffness", Range::positive()),
                                s->number("end_stop_damping", 0.0, Range::non_negative())};
  }
  return p;
}

std::unique_ptr<RigidMotion> make(const std::string& motion, const Section& body,
                                  const SceneContext& ctx) {
  const int dim = ctx.dim;
  const SymmetryCheck symmetric{ctx.symmetry_y};
  // a float's hinge, PTO points and CoG are its device's
  const auto device = device_of(body, dim);
  const char* cog_key = device ? "device" : "cog";
  if (motion == "prescribed") {
    const Section s = body.section("prescribed");
    PrescribedSpec p;
    p.mass = mass_properties(body, ctx, true);
    p.gravity = gravity_of(ctx);
    const std::string kind = s.choice("kind", {"translation", "rotation"}, "translation");
    if (kind == "translation") {
      p.kind = PrescribedSpec::Kind::Translation;
      p.direction = direction(s, "direction", dim, Eigen::Vector3d::UnitX());
      symmetric.in_plane(s, "direction", p.direction);
    } else {
      p.kind = PrescribedSpec::Kind::Rotation;
      p.direction = rotation_axis(s, dim);
      p.point = device_point(s, "point", dim, device, &geometry::DeviceGeometry::hinge, "hinge");
      symmetric.rotation_axis(s, "axis", p.direction);
    }
    if (device || body.has("cog")) symmetric.on_plane(body, cog_key, p.mass.cog);
    p.law = motion_law(s);
    return std::make_unique<PrescribedMotion>(p);
  }
  if (motion == "hinge") {
    const Section s = body.section("hinge");
    HingeSpec p;
    p.mass = mass_properties(body, ctx, false);
    p.gravity = gravity_of(ctx);
    p.point = device_point(s, "point", dim, device, &geometry::DeviceGeometry::hinge, "hinge");
    p.axis = rotation_axis(s, dim);
    p.theta0 = s.number("theta0", 0.0, Range::closed(-M_PI, M_PI));
    p.particle_angle = p.theta0;  // the shape builder generates the particles at theta0
    p.omega0 = s.number("omega0", 0.0);
    p.pto = pto_spec(body.section_if("pto"), dim, device);
    symmetric.rotation_axis(s, "axis", p.axis);
    symmetric.on_plane(body, cog_key, p.mass.cog);
    try {
      return std::make_unique<HingeMotion>(p);
    } catch (const MotionError& e) {
      body.fail("pto", e.what());
    }
  }
  if (motion == "slider") {
    const auto s = body.section_if("slider");
    SliderSpec p;
    p.mass = mass_properties(body, ctx, false, false);
    p.gravity = gravity_of(ctx);
    if (s) {
      p.direction = direction(*s, "direction", dim, Eigen::Vector3d::UnitZ());
      p.v0 = s->number("velocity0", 0.0);
    } else {
      p.direction = Eigen::Vector3d::UnitZ();
    }
    if (s) symmetric.in_plane(*s, "direction", p.direction);
    symmetric.on_plane(body, cog_key, p.mass.cog);
    return std::make_unique<SliderMotion>(p);
  }
  if (motion == "free") {
    const auto s = body.section_if("free");
    FreeSpec p;
    p.dim = dim;
    p.mass = mass_properties(body, ctx, false);
    p.gravity = gravity_of(ctx);
    if (s) {
      p.velocity0 = scene_vector(*s, "velocity0", dim, Eigen::Vector3d::Zero());
      if (dim == 2) {
        p.omega0 = Eigen::Vector3d(0, -s->number("omega0", 0.0), 0);  // counter-clockwise > 0
      } else {
        p.omega0 = scene_vector(*s, "omega0", 3, Eigen::Vector3d::Zero());
      }
      symmetric.in_plane(*s, "velocity0", p.velocity0);
      symmetric.rotation_axis(*s, "omega0", p.omega0);
    }
    symmetric.on_plane(body, cog_key, p.mass.cog);
    return std::make_unique<FreeMotion>(p);
  }
  return nullptr;
}

}  // namespace

std::unique_ptr<BodyMotion> build_rigid_motion(const std::string& motion, const Section& body,
                                               const SceneContext& ctx) {
  auto m = make(motion, body, ctx);
  if (!m) return nullptr;
  return std::make_unique<RigidBodyMotion>(motion, std::move(m));
}

}  // namespace wec::sph
