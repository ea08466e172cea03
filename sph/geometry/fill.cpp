#include "sph/geometry/fill.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <unordered_map>

namespace wec::geometry {

namespace {

// Visit every lattice point inside the box `b` (ordered x fastest, then y, then z).
void for_each_point(const Lattice& l, const Aabb& b,
                    const std::function<void(const Eigen::Vector3d&)>& visit) {
  if (!(l.dp > 0.0)) throw ShapeError("fill: lattice spacing dp must be positive");
  if (l.dim != 2 && l.dim != 3) throw ShapeError("fill: lattice dimension must be 2 or 3");
  if (b.empty()) return;
  if (!b.lo.allFinite() || !b.hi.allFinite()) {
    const bool y_unbounded = !std::isfinite(b.lo.y()) || !std::isfinite(b.hi.y());
    const bool xz_finite = std::isfinite(b.lo.x()) && std::isfinite(b.hi.x()) &&
                           std::isfinite(b.lo.z()) && std::isfinite(b.hi.z());
    if (!(l.dim == 2 && y_unbounded && xz_finite))
      throw ShapeError("fill: the shape is unbounded (a half-space outside an intersection?)");
  }
  auto range = [&](int axis, long& first, long& last) {
    first = static_cast<long>(std::ceil((b.lo[axis] - l.origin[axis]) / l.dp));
    last = static_cast<long>(std::floor((b.hi[axis] - l.origin[axis]) / l.dp));
  };
  long x0, x1, z0, z1, y0 = 0, y1 = 0;
  range(0, x0, x1);
  range(2, z0, z1);
  if (l.dim == 3) range(1, y0, y1);
  Eigen::Vector3d p = l.origin;
  for (long k = z0; k <= z1; ++k) {
    p.z() = l.origin.z() + k * l.dp;
    for (long j = y0; j <= y1; ++j) {
      p.y() = l.origin.y() + j * l.dp;
      for (long i = x0; i <= x1; ++i) {
        p.x() = l.origin.x() + i * l.dp;
        visit(p);
      }
    }
  }
}

}  // namespace

Lattice Lattice::centred(int dim, double dp) {
  Lattice l;
  l.dim = dim;
  l.dp = dp;
  l.origin = Eigen::Vector3d(dp / 2, dim == 3 ? dp / 2 : 0.0, dp / 2);
  return l;
}

double Lattice::cell_volume() const {
  return std::pow(dp, dim);
}

std::vector<Eigen::Vector3d> fill_solid(const Shape& shape, const Lattice& lattice) {
  std::vector<Eigen::Vector3d> out;
  for_each_point(lattice, shape.bounds(), [&](const Eigen::Vector3d& p) {
    if (shape.sdf(p) < 0.0) out.push_back(p);
  });
  return out;
}

std::vector<Eigen::Vector3d> fill_shell(const Shape& shape, const Lattice& lattice,
                                        double thickness) {
  if (!(thickness > 0.0)) throw ShapeError("fill_shell: thickness must be positive");
  std::vector<Eigen::Vector3d> out;
  for_each_point(lattice, shape.bounds(), [&](const Eigen::Vector3d& p) {
    const double d = shape.sdf(p);
    if (d < 0.0 && d > -thickness) out.push_back(p);
  });
  return out;
}

std::vector<Eigen::Vector3d> fill_fluid(const Shape& region, const std::vector<ShapePtr>& solids,
                                        const Lattice& lattice, double clearance) {
  std::vector<Eigen::Vector3d> out;
  for_each_point(lattice, region.bounds(), [&](const Eigen::Vector3d& p) {
    if (region.sdf(p) >= 0.0) return;
    for (const auto& s : solids)
      if (s->sdf(p) < clearance) return;
    out.push_back(p);
  });
  return out;
}

std::vector<Eigen::Vector3d> fill_surface_layers(const Shape& shape, int dim, double dp,
                                                 int layers) {
  if (!(dp > 0.0) || layers < 1)
    throw ShapeError("fill_surface_layers: dp and the layer count must be positive");
  const double fine = dp / 5.0, min_gap = 0.9 * dp;
  Lattice l = Lattice::centred(dim, fine);
  const auto sdf = [&shape](const Eigen::Vector3d& x) { return shape.sdf(x); };
  auto gradient = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d g = sdf_gradient(sdf, p, dim);
    const double n = g.norm();
    return n > 0.0 ? Eigen::Vector3d(g / n) : g;
  };
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < layers; ++k) {
    const double level = -(k + 0.5) * dp;
    // candidates within one fine cell of the level set, moved onto it (a few Newton steps)
    std::vector<Eigen::Vector3d> on;
    for_each_point(l, shape.bounds(), [&](const Eigen::Vector3d& p) {
      if (std::abs(shape.sdf(p) - level) >= fine) return;
      Eigen::Vector3d q = p;
      for (int it = 0; it < 4; ++it) q -= (shape.sdf(q) - level) * gradient(q);
      if (std::abs(shape.sdf(q) - level) < 1e-3 * dp) on.push_back(q);
    });
    if (on.empty()) break;
    // greedy thinning through a hash of min_gap cells: keep a point unless one kept is nearer
    const Eigen::Vector3d lo = shape.bounds().lo;
    auto cell = [&](const Eigen::Vector3d& q, int a) {
      return a == 1 && dim == 2 ? 0L : static_cast<long>(std::floor((q[a] - lo[a]) / min_gap));
    };
    auto key = [](long x, long y, long z) { return (x * 1000003L + y) * 1000033L + z; };
    std::unordered_map<long, std::vector<std::size_t>> table;
    std::vector<Eigen::Vector3d> kept;
    const long span_y = dim == 3 ? 1 : 0;
    for (const auto& q : on) {
      const long cx = cell(q, 0), cy = cell(q, 1), cz = cell(q, 2);
      bool near = false;
      for (long x = cx - 1; x <= cx + 1 && !near; ++x)
        for (long y = cy - span_y; y <= cy + span_y && !near; ++y)
          for (long z = cz - 1; z <= cz + 1 && !near; ++z) {
            const auto it = table.find(key(x, y, z));
            if (it == table.end()) continue;
            for (std::size_t i : it->second)
              if ((kept[i] - q).norm() < min_gap) near = true;
          }
      if (near) continue;
      table[key(cx, cy, cz)].push_back(kept.size());
      kept.push_back(q);
    }
    out.insert(out.end(), kept.begin(), kept.end());
  }
  return out;
}

std::vector<Eigen::Vector2d> convex_polygon_layers(const std::vector<Eigen::Vector2d>& outline,
                                                   double dp, int layers) {
  if (!(dp > 0.0) || layers < 1)
    throw ShapeError("convex_polygon_layers: dp and the layer count must be positive");
  const std::size_t n = outline.size();
  if (n < 3) throw ShapeError("convex_polygon_layers: a polygon needs 3 vertices");
  auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
  };
  // inward unit normals of the sides i -> i+1 (left of a counter-clockwise side)
  std::vector<Eigen::Vector2d> normal(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e = outline[(i + 1) % n] - outline[i];
    const Eigen::Vector2d f = outline[(i + 2) % n] - outline[(i + 1) % n];
    if (!(e.norm() > 0.0) || !(cross(e, f) > 0.0))
      throw ShapeError("convex_polygon_layers: the outline is not convex and counter-clockwise");
    normal[i] = Eigen::Vector2d(-e.y(), e.x()) / e.norm();
  }
  std::vector<Eigen::Vector2d> out;
  for (int k = 0; k < layers; ++k) {
    const double d = (k + 0.5) * dp;
    // vertex i of the offset polygon: where the offset sides i-1 and i meet
    std::vector<Eigen::Vector2d> v(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = normal[(i + n - 1) % n];
      const Eigen::Vector2d& b = normal[i];
      const double ra = a.dot(outline[i]) + d, rb = b.dot(outline[i]) + d;
      const double det = a.x() * b.y() - a.y() * b.x();
      v[i] = Eigen::Vector2d(ra * b.y() - rb * a.y(), a.x() * rb - b.x() * ra) / det;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d e = v[(i + 1) % n] - v[i];
      const Eigen::Vector2d side = outline[(i + 1) % n] - outline[i];
      if (!(e.dot(side) > 0.0))
        throw ShapeError("convex_polygon_layers: the polygon is too thin for the layers");
      const long m = std::max(1L, std::lround(e.norm() / dp));
      for (long j = 0; j < m; ++j) out.push_back(v[i] + (j + 0.5) / static_cast<double>(m) * e);
    }
  }
  return out;
}

int boundary_layers(double h, double dp) {
  if (!(h > 0.0) || !(dp > 0.0)) throw ShapeError("boundary_layers: h and dp must be positive");
  return static_cast<int>(std::ceil(2.0 * h / dp - 1e-9));
}

}  // namespace wec::geometry
