// Scene file -> Simulation. Sections are read in the order a scene file has them:
// domain, tank, fluid (blocks), bodies, effects, probes, output, time.
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

#include <fmt/format.h>

#include "sph/bodies/body_probe.hpp"
#include "sph/core/resolution.hpp"
#include "sph/geometry/ghost_node.hpp"
#include "sph/probes/global_probes.hpp"
#include "sph/probes/point_probes.hpp"
#include "sph/scene/float_device.hpp"
#include "sph/scene/scene.hpp"
#include "sph/scene/scene_context.hpp"

namespace wec::sph {

namespace {

using input::Range;
using input::Section;

std::array<double, 3> vec3(const std::vector<double>& v) {
  std::array<double, 3> a{};
  for (std::size_t d = 0; d < v.size() && d < 3; ++d) a[d] = v[d];
  return a;
}

// Lattice coordinate k along one axis of a tank wall box: inside [lo, hi) the lattice is aligned
// on lo; beyond hi it is aligned on hi, so walls always sit dp/2 outside each face.
struct Axis {
  double lo, hi, dp;
  long long inside;  // lattice points inside [lo, hi]
  double at(long long k) const {
    return k < inside ? lo + (k + 0.5) * dp : hi + (k - inside + 0.5) * dp;
  }
};

// Visits the tank wall particles (floor, side walls, optional lid) in a fixed order.
// With a symmetry plane at the tank's lower y there is no wall on that side (open_lower_y).
template <class Fn>
void for_each_wall_point(int dim, const Box& tank, double dp, long long layers, bool lid,
                         bool open_lower_y, Fn&& fn) {
  std::array<Axis, 3> axis;
  std::array<long long, 3> first{0, 0, 0}, last{1, 1, 1};  // k in [first, last)
  for (int d = 0; d < dim; ++d) {
    const double extent = tank.upper[d] - tank.lower[d];
    axis[d] = {tank.lower[d], tank.upper[d], dp,
               std::max(1LL, std::llround(std::floor(extent / dp + 1e-9)))};
    first[d] = -layers;
    last[d] = axis[d].inside + layers;
  }
  const int up = dim - 1;
  if (!lid) last[up] = axis[up].inside;
  if (open_lower_y && dim == 3) first[1] = 0;
  for (long long k = first[2]; k < last[2]; ++k)
    for (long long j = first[1]; j < last[1]; ++j)
      for (long long i = first[0]; i < last[0]; ++i) {
        const long long idx[3] = {i, j, k};
        bool inside = true;
        for (int d = 0; d < dim; ++d) inside = inside && idx[d] >= 0 && idx[d] < axis[d].inside;
        if (inside) continue;
        double x[3] = {0, 0, 0};
        for (int d = 0; d < dim; ++d) x[d] = axis[d].at(idx[d]);
        fn(x);
      }
}

// Lattice spacings along any axis of the tank or a block above which a scene is refused: counts
// of lattice points then fit a long long, and no fill runs for days.
constexpr double kMaxSpacings = 1e7;

// The number of points for_each_wall_point visits, from the lattice's extent (no visit).
double wall_point_count(int dim, const Box& tank, double dp, long long layers, bool lid,
                        bool open_lower_y) {
  double all = 1.0, interior = 1.0;
  for (int d = 0; d < dim; ++d) {
    const double inside = std::max(1.0, std::floor((tank.upper[d] - tank.lower[d]) / dp + 1e-9));
    double span = inside + 2.0 * static_cast<double>(layers);
    if (d == dim - 1 && !lid) span -= static_cast<double>(layers);
    if (d == 1 && dim == 3 && open_lower_y) span -= static_cast<double>(layers);
    all *= span;
    interior *= inside;
  }
  return all - interior;
}

struct FluidBlock {
  std::array<double, 3> lower{}, upper{}, velocity{};
  std::array<long long, 3> count{1, 1, 1};
  bool hydrostatic = true;
  double surface = 0.0;  // z of the block's top, for the hydrostatic initial density
};

bool boxes_overlap(int dim, const std::array<double, 3>& alo, const std::array<double, 3>& ahi,
                   const std::array<double, 3>& blo, const std::array<double, 3>& bhi) {
  for (int d = 0; d < dim; ++d)
    if (ahi[d] <= blo[d] || bhi[d] <= alo[d]) return false;
  return true;
}

// With a symmetry plane y = y0 a body is simulated as its half y > y0; the mirror images supply
// the rest. A body that reaches below the plane must be symmetric about it (its particles there
// the mirrors of those above), so that the half and its mirror are the body the scene describes;
// no particle may lie on the plane (it would be its own image, counted twice).
void keep_half_body(BodyParticles& body, double y0, double dp, const Section& section) {
  const std::size_t n = body.position.size() / 3;
  const double tol = 1e-6 * dp;
  auto key = [tol](double x, double y, double z) {
    return std::array<long long, 3>{std::llround(x / tol), std::llround(y / tol),
                                    std::llround(z / tol)};
  };
  std::set<std::array<long long, 3>> above;
  std::vector<std::array<double, 3>> below;
  std::vector<double> half;
  for (std::size_t k = 0; k < n; ++k) {
    const double* x = &body.position[3 * k];
    if (std::abs(x[1] - y0) < tol)
      section.fail("shape", fmt::format("a particle of the body lies on the symmetry plane y = "
                                        "{:.6g} m (at x = {:.6g}, z = {:.6g}): put the plane "
                                        "between two lattice planes",
                                        y0, x[0], x[2]));
    if (x[1] > y0) {
      above.insert(key(x[0], x[1], x[2]));
      half.insert(half.end(), x, x + 3);
    } else {
      below.push_back({x[0], x[1], x[2]});
    }
  }
  if (half.empty()) section.fail("shape", "the body lies below the symmetry plane");
  if (!below.empty()) {
    bool symmetric = below.size() * 2 == n;
    for (std::size_t k = 0; symmetric && k < below.size(); ++k)
      symmetric = above.count(key(below[k][0], 2.0 * y0 - below[k][1], below[k][2])) > 0;
    if (!symmetric)
      section.fail("shape",
                   fmt::format("the body is not symmetric about the symmetry plane y = {:.6g} m "
                               "(its particles below the plane are not the mirrors of those "
                               "above)",
                               y0));
  }
  body.position = std::move(half);
}

}  // namespace

Scene build_scene(input::Dictionary& dictionary) {
  Section root = dictionary.root();
  Scene scene;
  scene.file = dictionary.name();
  scene.text = dictionary.text();

  // ---- domain ----
  Section domain = root.section("domain");
  const int dim = static_cast<int>(domain.integer("dim", Range::closed(2, 3)));
  const std::size_t udim = static_cast<std::size_t>(dim);
  scene.dim = dim;
  const double dp = domain.number("dp", Range::positive());
  const double coefh = domain.number("coefh", 1.2, Range::closed(0.5, 3.0));
  const double h = coefh * std::sqrt(static_cast<double>(dim)) * dp;
  const long long max_particles = domain.integer("max_particles", 5'000'000, Range::positive());
  const std::string boundary = domain.choice("boundary", {"dbc", "mdbc"}, "dbc");
  // a symmetry plane at the tank's lower y (sph/core/mirror_halo.hpp): the scene is the half tank
  const bool symmetry = domain.choice("symmetry", {"none", "y"}, "none") == "y";
  if (symmetry && dim != 3) domain.fail("symmetry", "a symmetry plane needs dim = 3");
  if (symmetry && boundary == "mdbc")
    domain.fail("symmetry",
                "works with boundary = 'dbc' only (mDBC ghost nodes near the plane "
                "would miss the mirrored fluid)");

  // ---- tank ----
  Section tank = root.section("tank");
  const auto tank_lo = tank.numbers("lower", udim);
  const auto tank_hi = tank.numbers("upper", udim);
  for (std::size_t d = 0; d < udim; ++d) {
    if (!(tank_hi[d] - tank_lo[d] >= dp))
      tank.fail("upper", "the tank must be at least dp larger than 'lower' in every coordinate");
    // (counts of lattice points stay far inside long long, and llround never overflows)
    if (!((tank_hi[d] - tank_lo[d]) / dp < kMaxSpacings))
      domain.fail("dp", fmt::format("the tank spans {:.3g} spacings dp along one axis, more than "
                                    "{:.0e}: dp is too small for it",
                                    (tank_hi[d] - tank_lo[d]) / dp, kMaxSpacings));
  }
  scene.tank = {vec3(tank_lo), vec3(tank_hi)};
  const bool lid = tank.boolean("lid", false);
  const long long layers = tank.integer(
      "wall_layers", static_cast<long long>(std::ceil(2.0 * h / dp - 1e-9)), Range::closed(1, 20));

  // ---- resolution zones (sph/core/resolution.hpp) ----
  std::vector<ResolutionZone> zones;
  int levels = 1;
  double transition = 0.0;  // m per coarser h: the width over which h is graded
  if (auto res = root.section_if("resolution")) {
    transition = res->number("transition", 3.0, Range::non_negative());
    const auto zone_sections = res->sections("zones");
    if (zone_sections.empty())
      res->fail("zones", "[resolution] needs at least one [[resolution.zones]]");
    if (boundary == "mdbc")
      domain.fail("boundary",
                  "variable resolution works with boundary = 'dbc' only (the mDBC ghost-node "
                  "extrapolation assumes one particle spacing)");
    for (const Section& z : zone_sections) {
      ResolutionZone zone;
      const auto lo = z.numbers("lower", udim);
      const auto hi = z.numbers("upper", udim);
      for (std::size_t d = 0; d < udim; ++d)
        if (!(hi[d] > lo[d])) z.fail("upper", "must be above 'lower' in every coordinate");
      zone.lower = vec3(lo);
      zone.upper = vec3(hi);
      const double zone_dp = z.number("dp", Range::positive());
      const double ratio = std::log2(dp / zone_dp);
      zone.level = static_cast<int>(std::lround(ratio));
      if (std::abs(ratio - zone.level) > 1e-9 || zone.level < 1)
        z.fail("dp", fmt::format("must be domain.dp = {} m halved one or more times (dp / 2, "
                                 "dp / 4, ...), not {} m",
                                 dp, zone_dp));
      if (zone.level >= kMaxResolutionLevels)
        z.fail("dp", fmt::format("is {} halvings of domain.dp; at most {} are allowed", zone.level,
                                 kMaxResolutionLevels - 1));
      zones.push_back(zone);
    }
    // ratio 2 between neighbouring levels: a zone of level L > 1 lies inside one of level L - 1
    for (std::size_t k = 0; k < zones.size(); ++k) {
      levels = std::max(levels, zones[k].level + 1);
      if (zones[k].level == 1) continue;
      bool nested = false;
      for (const auto& outer : zones)
        if (outer.level == zones[k].level - 1) {
          bool inside = true;
          for (int d = 0; d < dim; ++d)
            inside = inside && zones[k].lower[d] >= outer.lower[d] &&
                     zones[k].upper[d] <= outer.upper[d];
          nested = nested || inside;
        }
      if (!nested)
        zone_sections[k].fail(
            "dp", fmt::format("a zone of dp {} m must lie inside a zone of dp {} m (the spacing "
                              "halves from one level to the next)",
                              dp * std::ldexp(1.0, -zones[k].level),
                              dp * std::ldexp(1.0, 1 - zones[k].level)));
    }
  }
  const Resolution resolution{dim, dp, h, 0.0, levels};
  auto smoothing_at = [&](const double* x, int level) {
    return level == 0
               ? h
               : graded_smoothing_length(zones, resolution, level, x, vec3(tank_lo), vec3(tank_hi),
                                         transition * resolution.smoothing_length(level - 1));
  };

  // ---- fluid ----
  Section fluid = root.section("fluid");
  const double rho0 = fluid.number("density", 1000.0, Range::positive());
  std::vector<double> g_default(udim, 0.0);
  g_default[udim - 1] = -9.81;
  const auto gravity_v = fluid.has("gravity") ? fluid.numbers("gravity", udim) : g_default;
  const double gamma = fluid.number("gamma", 7.0, Range::closed(1.0, 10.0));
  std::vector<FluidBlock> blocks;
  const auto block_sections = fluid.sections("blocks");
  if (block_sections.empty()) fluid.fail("blocks", "at least one [[fluid.blocks]] is required");
  double fluid_top = -std::numeric_limits<double>::infinity();
  for (const Section& b : block_sections) {
    FluidBlock blk;
    const auto lo = b.numbers("lower", udim);
    const auto hi = b.numbers("upper", udim);
    blk.lower = vec3(lo);
    blk.upper = vec3(hi);
    if (b.has("velocity")) blk.velocity = vec3(b.numbers("velocity", udim));
    blk.hydrostatic = b.boolean("hydrostatic", true);
    for (std::size_t d = 0; d < udim; ++d) {
      if (!(hi[d] > lo[d])) b.fail("upper", "must be above 'lower' in every coordinate");
      if (!((hi[d] - lo[d]) / dp < kMaxSpacings))
        b.fail("upper", "the block spans more spacings dp than the tank can hold");
      blk.count[d] = std::max(1LL, std::llround((hi[d] - lo[d]) / dp));
    }
    // inside the tank, clear of its walls
    const double tol = 1e-9 * dp;
    bool outside = false, crosses = false;
    for (std::size_t d = 0; d < udim; ++d) {
      if (hi[d] <= tank_lo[d] + tol || lo[d] >= tank_hi[d] - tol) outside = true;
      if (lo[d] < tank_lo[d] - tol || hi[d] > tank_hi[d] + tol) crosses = true;
    }
    if (outside) b.fail("lower", "the fluid block lies outside the tank");
    if (crosses) {
      const bool low = [&] {
        for (std::size_t d = 0; d < udim; ++d)
          if (lo[d] < tank_lo[d] - tol) return true;
        return false;
      }();
      b.fail(
          low ? "lower" : "upper",
          "the fluid block overlaps a tank wall (it must lie inside 'tank.lower'..'tank.upper')");
    }
    blk.surface = hi[udim - 1];
    fluid_top = std::max(fluid_top, blk.surface);
    blocks.push_back(blk);
  }
  const double depth = fluid_top - tank_lo[udim - 1];
  const double gmag =
      std::sqrt(std::inner_product(gravity_v.begin(), gravity_v.end(), gravity_v.begin(), 0.0));
  double c0 = 0.0;
  if (fluid.has("c0")) {
    c0 = fluid.number("c0", Range::positive());
  } else {
    const double coefsound = fluid.number("coefsound", 20.0, Range::closed(1.0, 200.0));
    c0 = coefsound * std::sqrt(std::max(gmag, 1e-12) * std::max(depth, dp));
  }

  SceneContext ctx;
  ctx.dim = dim;
  ctx.dp = dp;
  ctx.h = h;
  ctx.tank = scene.tank;
  ctx.eos = TaitEos{rho0, c0, gamma};
  ctx.gravity = vec3(gravity_v);
  if (symmetry) ctx.symmetry_y = tank_lo[1];
  ctx.max_particles = max_particles;
  ctx.depth = depth;

  // ---- bodies ----
  struct PendingBody {
    std::string name;
    BodyParticles particles;
    std::unique_ptr<BodyMotion> motion;
    int level = 0;  // resolution level its particles are made at
  };
  std::vector<PendingBody> pending;
  for (const Section& b : root.sections("bodies")) {
    PendingBody pb;
    pb.name = b.string("name");
    if (pb.name == "tank") b.fail("name", "'tank' is the name of the tank's walls");
    for (const auto& other : pending)
      if (other.name == pb.name) b.fail("name", fmt::format("a body named '{}' exists", pb.name));
    // a body whose solid lies in a zone is made at the finest such zone's spacing: made first at
    // the finest spacing of the scene (a body too small for the base dp may fit a zone's), then
    // again at its zone's if that is coarser
    auto context_at = [&](int level) {
      SceneContext c = ctx;
      c.dp = resolution.spacing(level);
      c.h = resolution.smoothing_length(level);
      return c;
    };
    const int finest = levels - 1;
    pb.particles = build_body_particles(b.string("shape"), b, context_at(finest));
    for (ResolutionZone z : zones) {
      // with a symmetry plane, a zone from the plane up is half of one mirrored about it (the
      // body is given whole)
      if (symmetry && z.lower[1] <= tank_lo[1] + 1e-9 * dp)
        z.lower[1] = std::min(z.lower[1], 2.0 * tank_lo[1] - z.upper[1]);
      bool inside = z.level > pb.level;
      for (int d = 0; d < dim; ++d)
        inside = inside && pb.particles.solid_lower[d] >= z.lower[d] &&
                 pb.particles.solid_upper[d] <= z.upper[d];
      if (inside) pb.level = z.level;
    }
    if (pb.level != finest)
      pb.particles = build_body_particles(b.string("shape"), b, context_at(pb.level));
    pb.motion = build_body_motion(b.string("motion", "fixed"), b, ctx);
    if (symmetry) keep_half_body(pb.particles, tank_lo[1], resolution.spacing(pb.level), b);
    if (pb.particles.check_fluid_overlap)
      for (std::size_t k = 0; k < blocks.size(); ++k)
        if (boxes_overlap(dim, blocks[k].lower, blocks[k].upper, pb.particles.solid_lower,
                          pb.particles.solid_upper))
          block_sections[k].fail("lower",
                                 fmt::format("the fluid block overlaps body '{}'", pb.name));
    pending.push_back(std::move(pb));
  }

  // ---- effects ----
  Effects effects = build_effects(root.section_if("effects"), ctx);
  if (effects.pair_model.diffuse_boundaries && boundary == "mdbc")
    root.section("effects")
        .section("density_diffusion")
        .fail("boundaries",
              "applies to DBC boundaries only: mDBC sets their density from the fluid");

  // ---- probes ----
  for (const Section& pr : root.sections("probes")) {
    const std::string kind = pr.choice(
        "kind", {"surface_elevation", "pressure", "front", "energy", "mass", "density", "body"},
        "");
    if (kind == "surface_elevation") {
      const auto at = pr.numbers("position", udim - 1);
      std::array<double, 2> xy{at[0], udim == 3 ? at[1] : 0.0};
      scene.probes.add(std::make_unique<SurfaceElevationProbe>(
          pr.string("name"), xy, tank_lo[udim - 1], tank_hi[udim - 1] + 2.0 * h));
    } else if (kind == "pressure") {
      scene.probes.add(
          std::make_unique<PressureProbe>(pr.string("name"), vec3(pr.numbers("position", udim))));
    } else if (kind == "front") {
      scene.probes.add(std::make_unique<FrontProbe>(pr.string("name", "front_x"), tank_lo[udim - 1],
                                                    pr.number("band", 2.0 * h, Range::positive())));
    } else if (kind == "energy") {
      scene.probes.add(std::make_unique<EnergyProbe>(pr.string("prefix", "")));
    } else if (kind == "mass") {
      scene.probes.add(std::make_unique<MassProbe>(pr.string("prefix", ""), zones, levels));
    } else if (kind == "density") {
      scene.probes.add(std::make_unique<DensityRangeProbe>(pr.string("prefix", "")));
    } else if (kind == "body") {  // a moving body's series (sph/bodies/body_probe.hpp)
      const std::string name = pr.string("body");
      std::size_t index = 0;
      for (; index < pending.size() && pending[index].name != name; ++index) {
      }
      if (index == pending.size())
        pr.fail("body", fmt::format("there is no body named '{}'", name));
      // body 0 of the simulation is the tank, so scene body k is simulation body k + 1
      scene.probes.add(
          std::make_unique<BodyProbe>(name, index + 1, pending[index].motion->channels()));
    }
  }
  {
    const auto ch = scene.probes.channels();
    for (std::size_t a = 0; a < ch.size(); ++a)
      for (std::size_t b = a + 1; b < ch.size(); ++b)
        if (ch[a].name == ch[b].name)
          root.fail("probes", fmt::format("two probe channels are named '{}'", ch[a].name));
  }

  // ---- output ----
  if (auto out = root.section_if("output")) {
    scene.output.series_interval = out->number("series_interval", 0.01, Range::positive());
    scene.output.snapshot_interval = out->number("snapshot_interval", 0.0, Range::non_negative());
    scene.output.checkpoint_interval =
        out->number("checkpoint_interval", 600.0, Range::non_negative());
  } else {
    scene.output = {0.01, 0.0, 600.0};
  }

  // ---- time ----
  Section time = root.section("time");
  scene.end_time = time.number("end", Range::positive());
  SolverSettings settings;
  settings.dim = dim;
  settings.dp = dp;
  settings.h = h;
  settings.eos = ctx.eos;
  settings.gravity = ctx.gravity;
  settings.model = effects.pair_model;
  settings.cfl = time.number("cfl", 0.2, Range::open_closed(0.0, 1.0));
  settings.dt_floor_factor = time.number("dt_floor", 0.05, Range::closed(0.0, 1.0));
  settings.boundary = boundary == "mdbc" ? BoundaryCondition::mdbc : BoundaryCondition::dbc;
  settings.symmetry_y = ctx.symmetry_y;
  settings.levels = levels;
  settings.shifting = effects.shifting;

  dictionary.check_all_used();

  // ---- the particle budget, before any particle is made ----
  // (counted, not made: the walls from the lattice's extent, so a tiny dp is refused at once)
  double count = wall_point_count(dim, scene.tank, dp, layers, lid, symmetry);
  for (const auto& b : blocks) {
    count += static_cast<double>(b.count[0]) * static_cast<double>(b.count[1]) *
             static_cast<double>(b.count[2]);
    // a zone of level L turns the particles of level L - 1 in it into 2^dim each
    for (const auto& z : zones) {
      double overlap = 1.0;
      for (int d = 0; d < dim; ++d)
        overlap *=
            std::max(0.0, std::min(z.upper[d], b.upper[d]) - std::max(z.lower[d], b.lower[d]));
      count += overlap * (1.0 / std::pow(resolution.spacing(z.level), dim) -
                          1.0 / std::pow(resolution.spacing(z.level - 1), dim));
    }
  }
  for (const auto& b : pending) count += static_cast<double>(b.particles.position.size() / udim);
  if (count > static_cast<double>(max_particles))
    domain.fail(domain.has("max_particles") ? "max_particles" : "dp",
                fmt::format("the scene makes {:.0f} particles, more than max_particles = {}", count,
                            max_particles));

  // ---- particles: fluid blocks, tank walls, bodies (ids in that order) ----
  Particles particles;
  particles.dim = dim;
  const double zero[3] = {0, 0, 0};
  auto inside_a_solid = [&](const double* x) {
    const Eigen::Vector3d w =
        dim == 2 ? Eigen::Vector3d(x[0], 0, x[1]) : Eigen::Vector3d(x[0], x[1], x[2]);
    for (const auto& pb : pending)
      if (pb.particles.solid && pb.particles.solid->sdf(w) < 0.0) return true;
    return false;
  };
  for (const auto& b : blocks) {
    // the particle of lattice cell `cell` (sizes) centred at x, or, where a zone of the next level
    // holds x, the 2^dim particles of its halves (in a fixed order)
    auto fill_cell = [&](auto&& self, const double* x, const double* cell, int level) -> void {
      if (refined_level(zones, dim, x, level) > level) {
        const double half[3] = {0.5 * cell[0], 0.5 * cell[1], 0.5 * cell[2]};
        for (int c = 0; c < (1 << dim); ++c) {
          double xc[3] = {0, 0, 0};
          for (int d = 0; d < dim; ++d) xc[d] = x[d] + ((c >> d) & 1 ? 0.25 : -0.25) * cell[d];
          self(self, xc, half, level + 1);
        }
        return;
      }
      if (inside_a_solid(x)) return;  // fluid is cut around shaped bodies
      const double depth_here = b.surface - x[dim - 1];
      const double rho = b.hydrostatic ? ctx.eos.density(rho0 * gmag * depth_here) : rho0;
      particles.add(x, b.velocity.data(), rho, ParticleKind::fluid, -1, level,
                    smoothing_at(x, level));
    };
    double cell[3] = {0, 0, 0};
    for (int d = 0; d < dim; ++d) cell[d] = (b.upper[d] - b.lower[d]) / b.count[d];
    for (long long k = 0; k < b.count[2]; ++k)
      for (long long j = 0; j < b.count[1]; ++j)
        for (long long i = 0; i < b.count[0]; ++i) {
          const long long idx[3] = {i, j, k};
          double x[3];
          for (int d = 0; d < dim; ++d)
            x[d] = b.lower[d] + (idx[d] + 0.5) * (b.upper[d] - b.lower[d]) / b.count[d];
          fill_cell(fill_cell, x, cell, 0);
        }
  }
  std::vector<Body> bodies;
  {
    Body t;
    t.name = "tank";
    t.first_id = static_cast<std::int64_t>(particles.size());
    // wall particles under a fluid block start at the block's hydrostatic density, so the
    // water does not first sink into the walls to compress them
    const double reach = layers * dp;
    for_each_wall_point(dim, scene.tank, dp, layers, lid, symmetry, [&](const double* x) {
      double rho = rho0;
      for (const auto& b : blocks) {
        if (!b.hydrostatic) continue;
        bool below = x[dim - 1] < b.surface;
        for (int d = 0; d < dim - 1; ++d)
          below = below && x[d] > b.lower[d] - reach && x[d] < b.upper[d] + reach;
        if (below) rho = std::max(rho, ctx.eos.density(rho0 * gmag * (b.surface - x[dim - 1])));
      }
      particles.add(x, zero, rho, ParticleKind::wall, 0);
    });
    t.count = particles.size() - static_cast<std::size_t>(t.first_id);
    if (static_cast<double>(t.count) !=
        wall_point_count(dim, scene.tank, dp, layers, lid, symmetry))
      throw std::logic_error(
          "build_scene: the wall count of the particle budget is not the walls'");
    t.motion = std::make_unique<FixedMotion>();
    bodies.push_back(std::move(t));
  }
  for (auto& pb : pending) {
    Body b;
    b.name = pb.name;
    b.first_id = static_cast<std::int64_t>(particles.size());
    const bool active = pb.motion->moves() || pb.motion->needs_load();
    const int index = static_cast<int>(bodies.size());
    for (std::size_t k = 0; k < pb.particles.position.size() / udim; ++k) {
      // under a hydrostatic block a body particle starts at the hydrostatic density, as the
      // tank walls do, so a floating body does not first sink to compress its particles
      const double* x = &pb.particles.position[k * udim];
      double rho = rho0;
      for (const auto& blk : blocks) {
        bool below = blk.hydrostatic && x[dim - 1] < blk.surface;
        for (int d = 0; d < dim - 1; ++d)
          below = below && x[d] > blk.lower[d] && x[d] < blk.upper[d];
        if (below) rho = std::max(rho, ctx.eos.density(rho0 * gmag * (blk.surface - x[dim - 1])));
      }
      particles.add(x, zero, rho, active ? ParticleKind::body : ParticleKind::wall, index, pb.level,
                    smoothing_at(x, pb.level));
    }
    b.count = particles.size() - static_cast<std::size_t>(b.first_id);
    b.motion = std::move(pb.motion);
    bodies.push_back(std::move(b));
  }

  // the cell grid covers the tank with its walls and some room above
  for (int d = 0; d < dim; ++d) {
    settings.grid_lower[d] = tank_lo[d] - (layers + 1) * dp;
    settings.grid_upper[d] = tank_hi[d] + (layers + 1) * dp;
  }
  settings.grid_upper[dim - 1] += 0.5 * (tank_hi[udim - 1] - tank_lo[udim - 1]);
  // mdbc: each boundary particle's ghost node, mirrored through the solid it belongs to (the
  // tank's walls through the faces of its interior)
  std::vector<double> ghost_offset;
  if (settings.boundary == BoundaryCondition::mdbc) {
    ghost_offset.assign(3 * particles.size(), 0.0);
    auto world = [&](std::size_t i) {
      const double* x = &particles.position[i * udim];
      return dim == 2 ? Eigen::Vector3d(x[0], 0, x[1]) : Eigen::Vector3d(x[0], x[1], x[2]);
    };
    // a 2D shape is the y = 0 slice of a 3D one, so 2D boxes get a wide y extent
    auto box_of = [&](const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
      constexpr double wide = 1e6;
      return dim == 2 ? geometry::box({lo[0], -wide, lo[1]}, {hi[0], wide, hi[1]})
                      : geometry::box({lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]});
    };
    const auto interior = box_of(scene.tank.lower, scene.tank.upper);
    for (std::size_t bi = 0; bi < bodies.size(); ++bi) {
      geometry::ShapePtr solid;
      if (bi > 0) {
        const auto& bp = pending[bi - 1].particles;
        solid = bp.solid ? bp.solid : box_of(bp.solid_lower, bp.solid_upper);
      }
      const std::size_t first = static_cast<std::size_t>(bodies[bi].first_id);
      for (std::size_t i = first; i < first + bodies[bi].count; ++i) {
        const Eigen::Vector3d x = world(i);
        Eigen::Vector3d off = Eigen::Vector3d::Zero();
        if (bi == 0)
          off = geometry::ghost_offset_into(*interior, x, dim);
        else if (solid->sdf(x) < 0.0)
          off = geometry::ghost_offset(*solid, x, dim);
        for (int d = 0; d < 3; ++d) ghost_offset[3 * i + d] = off[d];
      }
    }
  }
  scene.simulation =
      std::make_unique<Simulation>(settings, std::move(particles), std::move(bodies),
                                   std::move(effects.particle_effects), std::move(ghost_offset));
  return scene;
}

Scene load_scene(const std::string& file, const std::vector<std::string>& overrides) {
  auto dictionary = input::Dictionary::from_file(file);
  // a float's device file written into the text, so that run.h5 holds the numbers the run used
  // and `--set bodies.NAME.device.mass=...` reaches them
  if (std::string text = with_device_files_inline(dictionary->text(), file);
      text != dictionary->text())
    dictionary = input::Dictionary::from_string(text, file);
  for (const auto& s : overrides) dictionary->set(s);
  return build_scene(*dictionary);
}

Scene load_stored_scene(const std::string& stored_text, const std::string& file) {
  return build_scene(*input::Dictionary::from_stored_text(stored_text, file));
}

}  // namespace wec::sph
