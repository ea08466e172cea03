#include "rom/surface_clipping.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace wec::rom {

namespace {
constexpr double pi = std::numbers::pi;

// Point on segment a-b where z = eta (a and b on opposite sides).
Eigen::Vector3d cut(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double eta) {
  const double t = (eta - a.z()) / (b.z() - a.z());
  return a + t * (b - a);
}

struct Accumulator {
  Eigen::Vector3d origin;
  double volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  void tet(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
    const Eigen::Vector3d a = p0 - origin, b = p1 - origin, c = p2 - origin;
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    moment += v * (a + b + c) / 4.0;
  }
  void tri(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1) {  // 2D: (O, p0, p1)
    const Eigen::Vector3d a = p0 - origin, b = p1 - origin;
    const double v = 0.5 * (a.x() * b.z() - b.x() * a.z());  // ccw in (x, z), z up: area > 0
    volume += v;
    moment += v * (a + b) / 3.0;
  }
  Submerged result() const {
    Submerged s;
    s.volume = volume;
    s.centroid = volume > 0.0 ? Eigen::Vector3d(origin + moment / volume) : origin;
    return s;
  }
};
}  // namespace

TriangleMesh TriangleMesh::transformed(const geometry::DeviceGeometry& g, double theta) const {
  TriangleMesh m = *this;
  for (auto& v : m.vertices) v = g.rotate(v, theta);
  return m;
}

double TriangleMesh::volume() const {
  Accumulator acc{vertices.empty() ? Eigen::Vector3d::Zero() : vertices[0]};
  for (const auto& t : triangles) acc.tet(vertices[t[0]], vertices[t[1]], vertices[t[2]]);
  return acc.volume;
}

TriangleMesh float_mesh(const geometry::DeviceGeometry& g, int n_around) {
  if (n_around < 8 || n_around % 4 != 0)
    throw HydrostaticsError(
        fmt::format("float mesh: n_around = {} must be a multiple of 4, >= 8", n_around));
  const int n_lat = n_around / 4;
  const double R = g.radius, Hc = g.cylinder_height;
  const Eigen::Vector3d c = g.sphere_centre;
  TriangleMesh m;
  // rings from the bottom pole (excluded) up to the equator, then the top rim
  auto ring_point = [&](double polar, double az, double z_off) {
    // polar measured from the downward axis; the ring at polar = π/2 is the equator
    return Eigen::Vector3d(c.x() + R * std::sin(polar) * std::cos(az),
                           c.y() + R * std::sin(polar) * std::sin(az),
                           c.z() - R * std::cos(polar) + z_off);
  };
  m.vertices.push_back(c - Eigen::Vector3d(0, 0, R));  // bottom pole, index 0
  for (int i = 1; i <= n_lat; ++i)
    for (int j = 0; j < n_around; ++j)
      m.vertices.push_back(ring_point(0.5 * pi * i / n_lat, 2.0 * pi * j / n_around, 0.0));
  const int top_ring = static_cast<int>(m.vertices.size());
  for (int j = 0; j < n_around; ++j)
    m.vertices.push_back(ring_point(0.5 * pi, 2.0 * pi * j / n_around, Hc));
  const int top_centre = static_cast<int>(m.vertices.size());
  m.vertices.push_back(c + Eigen::Vector3d(0, 0, Hc));
  auto ring = [&](int i, int j) { return 1 + (i - 1) * n_around + (j % n_around); };
  // Outward = counter-clockwise seen from outside. Azimuth grows counter-clockwise seen from +z.
  for (int j = 0; j < n_around; ++j) m.triangles.push_back({0, ring(1, j + 1), ring(1, j)});
  for (int i = 1; i < n_lat; ++i)
    for (int j = 0; j < n_around; ++j) {
      m.triangles.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)});
    }
  auto top = [&](int j) { return top_ring + (j % n_around); };
  for (int j = 0; j < n_around; ++j) {
    m.triangles.push_back({ring(n_lat, j), ring(n_lat, j + 1), top(j + 1)});
    m.triangles.push_back({ring(n_lat, j), top(j + 1), top(j)});
    m.triangles.push_back({top_centre, top(j), top(j + 1)});
  }
  return m;
}

Submerged clip_below(const TriangleMesh& mesh, double eta) {
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  for (const auto& v : mesh.vertices) o += v;
  if (!mesh.vertices.empty()) o /= static_cast<double>(mesh.vertices.size());
  o.z() = eta;
  Accumulator acc{o};
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d* p[3] = {&mesh.vertices[t[0]], &mesh.vertices[t[1]],
                                   &mesh.vertices[t[2]]};
    int below = 0, first_below = -1, first_above = -1;
    for (int k = 0; k < 3; ++k) {
      if (p[k]->z() < eta) {
        ++below;
        if (first_below < 0) first_below = k;
      } else if (first_above < 0) {
        first_above = k;
      }
    }
    if (below == 0) continue;
    if (below == 3) {
      acc.tet(*p[0], *p[1], *p[2]);
      continue;
    }
    if (below == 1) {  // keep the corner triangle at the wet vertex, same orientation
      const int k = first_below;
      const auto& a = *p[k];
      const auto& b = *p[(k + 1) % 3];
      const auto& c = *p[(k + 2) % 3];
      acc.tet(a, cut(a, b, eta), cut(a, c, eta));
    } else {  // two wet: keep the quadrilateral, as two triangles
      const int k = first_above;
      const auto& a = *p[k];
      const auto& b = *p[(k + 1) % 3];
      const auto& c = *p[(k + 2) % 3];
      const Eigen::Vector3d ab = cut(a, b, eta), ac = cut(a, c, eta);
      acc.tet(ab, b, c);
      acc.tet(ab, c, ac);
    }
  }
  return acc.result();
}

Polygon float_polygon(const geometry::DeviceGeometry& g, int n_arc) {
  if (n_arc < 2)
    throw HydrostaticsError(fmt::format("float polygon: n_arc = {} must be >= 2", n_arc));
  const double R = g.radius, Hc = g.cylinder_height;
  const Eigen::Vector3d c = g.sphere_centre;
  Polygon p;
  // counter-clockwise in (x, z): left end of the diameter, down round the bottom, up the right side
  for (int i = 0; i <= n_arc; ++i) {
    const double phi = pi + pi * i / n_arc;
    p.emplace_back(c.x() + R * std::cos(phi), 0.0, c.z() + R * std::sin(phi));
  }
  p.emplace_back(c.x() + R, 0.0, c.z() + Hc);
  p.emplace_back(c.x() - R, 0.0, c.z() + Hc);
  return p;
}

Polygon transformed(const Polygon& p, const geometry::DeviceGeometry& g, double theta) {
  Polygon q = p;
  for (auto& v : q) v = g.rotate(v, theta);
  return q;
}

Submerged clip_below(const Polygon& polygon, double eta) {
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  for (const auto& v : polygon) o += v;
  if (!polygon.empty()) o /= static_cast<double>(polygon.size());
  o.z() = eta;
  Accumulator acc{o};
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = polygon[i];
    const auto& b = polygon[(i + 1) % n];
    const bool wa = a.z() < eta, wb = b.z() < eta;
    if (wa && wb)
      acc.tri(a, b);
    else if (wa)
      acc.tri(a, cut(a, b, eta));
    else if (wb)
      acc.tri(cut(a, b, eta), b);
  }
  return acc.result();
}

}  // namespace wec::rom
