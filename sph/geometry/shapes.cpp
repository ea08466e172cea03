#include "sph/geometry/shapes.hpp"

#include <algorithm>
#include <cmath>

namespace wec::geometry {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Aabb whole_space() {
  Aabb b;
  b.lo.setConstant(-kInf);
  b.hi.setConstant(kInf);
  return b;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw ShapeError(what);
}

class Box final : public Shape {
 public:
  Box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
      : centre_((lo + hi) / 2), half_((hi - lo) / 2) {}
  double sdf(const Eigen::Vector3d& p) const override {
    const Eigen::Vector3d q = (p - centre_).cwiseAbs() - half_;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  }
  Aabb bounds() const override { return {centre_ - half_, centre_ + half_}; }

 private:
  Eigen::Vector3d centre_, half_;
};

class Sphere final : public Shape {
 public:
  Sphere(const Eigen::Vector3d& c, double r) : c_(c), r_(r) {}
  double sdf(const Eigen::Vector3d& p) const override { return (p - c_).norm() - r_; }
  Aabb bounds() const override {
    return {c_ - Eigen::Vector3d::Constant(r_), c_ + Eigen::Vector3d::Constant(r_)};
  }

 private:
  Eigen::Vector3d c_;
  double r_;
};

// Exact SDF of a capped cylinder (Quilez's formulation).
class Cylinder final : public Shape {
 public:
  Cylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) : a_(a), b_(b), r_(r) {}
  double sdf(const Eigen::Vector3d& p) const override {
    const Eigen::Vector3d ba = b_ - a_, pa = p - a_;
    const double baba = ba.dot(ba), paba = pa.dot(ba);
    const double x = (pa * baba - ba * paba).norm() - r_ * baba;
    const double y = std::abs(paba - baba * 0.5) - baba * 0.5;
    const double x2 = x * x, y2 = y * y * baba;
    const double d =
        std::max(x, y) < 0.0 ? -std::min(x2, y2) : (x > 0.0 ? x2 : 0.0) + (y > 0.0 ? y2 : 0.0);
    return std::copysign(std::sqrt(std::abs(d)), d) / baba;
  }
  Aabb bounds() const override {
    const Eigen::Vector3d e = (b_ - a_).normalized();
    const Eigen::Vector3d ext =
        r_ * (Eigen::Vector3d::Ones() - e.cwiseProduct(e)).cwiseMax(0.0).cwiseSqrt();
    return {a_.cwiseMin(b_) - ext, a_.cwiseMax(b_) + ext};
  }

 private:
  Eigen::Vector3d a_, b_;
  double r_;
};

class HalfSpace final : public Shape {
 public:
  HalfSpace(const Eigen::Vector3d& point, const Eigen::Vector3d& n)
      : p_(point), n_(n.normalized()) {}
  double sdf(const Eigen::Vector3d& p) const override { return n_.dot(p - p_); }
  Aabb bounds() const override { return whole_space(); }

 private:
  Eigen::Vector3d p_, n_;
};

// Exact SDF of a simple polygon (Quilez), extruded along y.
class PolygonPrism final : public Shape {
 public:
  PolygonPrism(std::vector<Eigen::Vector2d> v, double y_lo, double y_hi)
      : v_(std::move(v)), y_lo_(y_lo), y_hi_(y_hi) {}
  double sdf(const Eigen::Vector3d& p3) const override {
    const Eigen::Vector2d p(p3.x(), p3.z());
    double d = (p - v_[0]).squaredNorm();
    double s = 1.0;
    for (std::size_t i = 0, j = v_.size() - 1; i < v_.size(); j = i++) {
      const Eigen::Vector2d e = v_[j] - v_[i], w = p - v_[i];
      const Eigen::Vector2d b = w - e * std::clamp(w.dot(e) / e.dot(e), 0.0, 1.0);
      d = std::min(d, b.squaredNorm());
      const bool c1 = p.y() >= v_[i].y(), c2 = p.y()<v_[j].y(), c3 = e.x() * w.y()> e.y() * w.x();
      if ((c1 && c2 && c3) || (!c1 && !c2 && !c3)) s = -s;
    }
    const double d2 = s * std::sqrt(d);
    if (!std::isfinite(y_lo_) && !std::isfinite(y_hi_)) return d2;
    const double dy = std::max(y_lo_ - p3.y(), p3.y() - y_hi_);
    return std::min(std::max(d2, dy), 0.0) + std::hypot(std::max(d2, 0.0), std::max(dy, 0.0));
  }
  Aabb bounds() const override {
    Aabb b;
    for (const auto& v : v_) {
      b.lo = b.lo.cwiseMin(Eigen::Vector3d(v.x(), y_lo_, v.y()));
      b.hi = b.hi.cwiseMax(Eigen::Vector3d(v.x(), y_hi_, v.y()));
    }
    b.lo.y() = y_lo_;
    b.hi.y() = y_hi_;
    return b;
  }

 private:
  std::vector<Eigen::Vector2d> v_;
  double y_lo_, y_hi_;
};

class Union final : public Shape {
 public:
  explicit Union(std::vector<ShapePtr> parts) : parts_(std::move(parts)) {}
  double sdf(const Eigen::Vector3d& p) const override {
    double d = kInf;
    for (const auto& s : parts_) d = std::min(d, s->sdf(p));
    return d;
  }
  Aabb bounds() const override {
    Aabb b;
    for (const auto& s : parts_) b = b.merged(s->bounds());
    return b;
  }

 private:
  std::vector<ShapePtr> parts_;
};

class Intersection final : public Shape {
 public:
  explicit Intersection(std::vector<ShapePtr> parts) : parts_(std::move(parts)) {}
  double sdf(const Eigen::Vector3d& p) const override {
    double d = -kInf;
    for (const auto& s : parts_) d = std::max(d, s->sdf(p));
    return d;
  }
  Aabb bounds() const override {
    Aabb b = whole_space();
    for (const auto& s : parts_) b = b.intersected(s->bounds());
    return b;
  }

 private:
  std::vector<ShapePtr> parts_;
};

class Difference final : public Shape {
 public:
  Difference(ShapePtr a, ShapePtr b) : a_(std::move(a)), b_(std::move(b)) {}
  double sdf(const Eigen::Vector3d& p) const override { return std::max(a_->sdf(p), -b_->sdf(p)); }
  Aabb bounds() const override { return a_->bounds(); }

 private:
  ShapePtr a_, b_;
};

class Inset final : public Shape {
 public:
  Inset(ShapePtr s, double depth) : s_(std::move(s)), depth_(depth) {}
  double sdf(const Eigen::Vector3d& p) const override { return s_->sdf(p) + depth_; }
  Aabb bounds() const override { return s_->bounds(); }  // still contains the smaller shape

 private:
  ShapePtr s_;
  double depth_;
};

class Transformed final : public Shape {
 public:
  Transformed(ShapePtr s, const Eigen::Matrix3d& r, const Eigen::Vector3d& t)
      : s_(std::move(s)), r_(r), t_(t) {}
  double sdf(const Eigen::Vector3d& p) const override { return s_->sdf(r_.transpose() * (p - t_)); }
  Aabb bounds() const override {
    const Aabb c = s_->bounds();
    if (!c.lo.allFinite() || !c.hi.allFinite()) return whole_space();
    Aabb b;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner((k & 1) ? c.hi.x() : c.lo.x(), (k & 2) ? c.hi.y() : c.lo.y(),
                                   (k & 4) ? c.hi.z() : c.lo.z());
      const Eigen::Vector3d q = r_ * corner + t_;
      b.lo = b.lo.cwiseMin(q);
      b.hi = b.hi.cwiseMax(q);
    }
    return b;
  }

 private:
  ShapePtr s_;
  Eigen::Matrix3d r_;
  Eigen::Vector3d t_;
};

}  // namespace

Aabb Aabb::merged(const Aabb& o) const {
  return {lo.cwiseMin(o.lo), hi.cwiseMax(o.hi)};
}
Aabb Aabb::intersected(const Aabb& o) const {
  return {lo.cwiseMax(o.lo), hi.cwiseMin(o.hi)};
}
Aabb Aabb::expanded(double margin) const {
  return {lo - Eigen::Vector3d::Constant(margin), hi + Eigen::Vector3d::Constant(margin)};
}

ShapePtr box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  require((hi.array() > lo.array()).all(),
          "box: every upper corner coordinate must exceed the lower one");
  return std::make_shared<Box>(lo, hi);
}

ShapePtr sphere(const Eigen::Vector3d& centre, double radius) {
  require(radius > 0.0, "sphere: radius must be positive");
  return std::make_shared<Sphere>(centre, radius);
}

ShapePtr cylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  require(radius > 0.0, "cylinder: radius must be positive");
  require((b - a).norm() > 0.0, "cylinder: the two axis end points coincide");
  return std::make_shared<Cylinder>(a, b, radius);
}

ShapePtr half_space(const Eigen::Vector3d& point, const Eigen::Vector3d& outward_normal) {
  require(outward_normal.norm() > 0.0, "half_space: normal must be non-zero");
  return std::make_shared<HalfSpace>(point, outward_normal);
}

ShapePtr polygon_prism(const std::vector<Eigen::Vector2d>& xz, double y_lo, double y_hi) {
  require(xz.size() >= 3, "polygon_prism: a polygon needs at least 3 vertices");
  require(y_hi > y_lo, "polygon_prism: y_hi must exceed y_lo");
  return std::make_shared<PolygonPrism>(xz, y_lo, y_hi);
}

ShapePtr unite(std::vector<ShapePtr> parts) {
  require(!parts.empty(), "unite: no shapes given");
  return std::make_shared<Union>(std::move(parts));
}

ShapePtr intersect(std::vector<ShapePtr> parts) {
  require(!parts.empty(), "intersect: no shapes given");
  return std::make_shared<Intersection>(std::move(parts));
}

ShapePtr subtract(ShapePtr from, ShapePtr removed) {
  return std::make_shared<Difference>(std::move(from), std::move(removed));
}

ShapePtr inset(ShapePtr shape, double depth) {
  require(depth >= 0.0, "inset: depth must not be negative");
  return depth == 0.0 ? shape : std::make_shared<Inset>(std::move(shape), depth);
}

ShapePtr transformed(ShapePtr shape, const Eigen::Matrix3d& rotation,
                     const Eigen::Vector3d& translation) {
  return std::make_shared<Transformed>(std::move(shape), rotation, translation);
}

ShapePtr rotated_about(ShapePtr shape, const Eigen::Vector3d& point, const Eigen::Vector3d& axis,
                       double angle) {
  require(axis.norm() > 0.0, "rotated_about: axis must be non-zero");
  const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return transformed(std::move(shape), r, point - r * point);
}

double WedgeSection::area() const {
  const double half = breadth / 2;
  return half * half * std::tan(deadrise) + breadth * side_height;
}

std::vector<Eigen::Vector2d> WedgeSection::outline() const {
  const double half = breadth / 2, rise = half * std::tan(deadrise);
  std::vector<Eigen::Vector2d> v{keel, keel + Eigen::Vector2d(half, rise)};
  if (side_height > 0.0) {
    v.push_back(keel + Eigen::Vector2d(half, rise + side_height));
    v.push_back(keel + Eigen::Vector2d(-half, rise + side_height));
  }
  v.push_back(keel + Eigen::Vector2d(-half, rise));
  return v;
}

ShapePtr wedge(const WedgeSection& w, double y_lo, double y_hi) {
  require(w.deadrise > 0.0 && w.deadrise < M_PI / 2, "wedge: deadrise must lie in (0, 90) degrees");
  require(w.breadth > 0.0, "wedge: breadth must be positive");
  require(w.side_height >= 0.0, "wedge: side height must not be negative");
  return polygon_prism(w.outline(), y_lo, y_hi);
}

double FloatBody::volume_3d() const {
  return 2.0 / 3.0 * M_PI * std::pow(radius, 3) + M_PI * radius * radius * cylinder_height;
}

double FloatBody::area_2d() const {
  return M_PI * radius * radius / 2 + 2 * radius * cylinder_height;
}

ShapePtr float_body(const FloatBody& f) {
  require(f.radius > 0.0, "float: radius must be positive");
  require(f.cylinder_height > 0.0, "float: cylinder height must be positive");
  require(f.arm_radius >= 0.0, "float: arm radius must not be negative");
  const Eigen::Vector3d top = f.sphere_centre + Eigen::Vector3d(0, 0, f.cylinder_height);
  // Lower hemisphere + cylinder, as the sphere cut at the top plane + the cylinder: the parts
  // overlap, so the union's sdf stays negative across the plane through the sphere centre. A
  // hemisphere meeting the cylinder there made that plane an inner surface (sdf 0): the lattice
  // points on it were left out, and an inset hull split in two at the waterline.
  auto capped_sphere =
      intersect({sphere(f.sphere_centre, f.radius), half_space(top, Eigen::Vector3d::UnitZ())});
  std::vector<ShapePtr> parts{capped_sphere, cylinder(f.sphere_centre, top, f.radius)};
  if (f.arm_radius > 0.0) {
    require((top - f.hinge).norm() > f.arm_radius, "float: hinge lies on the float top");
    parts.push_back(cylinder(f.hinge, top, f.arm_radius));
  }
  return unite(std::move(parts));
}

}  // namespace wec::geometry
