#include "rom/hydrostatics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <fmt/format.h>

namespace wec::rom {

namespace {
constexpr double pi = std::numbers::pi;

// Tanh-sinh (double-exponential) rule on [-1, 1]: nodes x_k = tanh(π/2 sinh(k h)). It integrates
// functions with algebraic endpoint singularities (the sqrt at a tangency, the pole of the
// sphere's radius at its bottom) to round-off. Stored as distance from the nearer end, so nodes
// next to an end keep their precision.
struct TanhSinh {
  static constexpr double step = 1.0 / 8.0;
  static constexpr int n = 27;  // t up to n*step = 3.4: weights below 1e-16 beyond
  std::array<double, n + 1> gap{}, weight{};
  TanhSinh() {
    for (int k = 0; k <= n; ++k) {
      const double t = k * step;
      const double u = 0.5 * pi * std::sinh(t);
      gap[k] = 2.0 / (std::exp(2.0 * u) + 1.0);  // 1 − tanh(u)
      const double cu = std::cosh(u);
      weight[k] = 0.5 * pi * std::cosh(t) / (cu * cu) * step;
    }
  }
  template <class F>
  Eigen::Vector3d integrate(double a, double b, const F& f) const {
    const double half = 0.5 * (b - a);
    Eigen::Vector3d s = weight[0] * f(a + half);
    for (int k = 1; k <= n; ++k) s += weight[k] * (f(a + half * gap[k]) + f(b - half * gap[k]));
    return half * s;
  }
};

const TanhSinh& tanh_sinh() {
  static const TanhSinh rule;  // immutable after construction
  return rule;
}

void require_radius(double R) {
  if (!(R > 0.0)) throw HydrostaticsError(fmt::format("hydrostatics: radius {} must be > 0", R));
}
}  // namespace

double cap_volume(double R, double d) {
  require_radius(R);
  const double h = std::clamp(R - d, 0.0, 2.0 * R);
  return pi * h * h * (3.0 * R - h) / 3.0;
}

double cap_centroid_depth(double R, double d) {
  const double h = std::clamp(R - d, 0.0, 2.0 * R);
  if (h <= 0.0) return R;  // the limit: a vanishing cap sits at the bottom
  return 3.0 * (2.0 * R - h) * (2.0 * R - h) / (4.0 * (3.0 * R - h));
}

double segment_area(double R, double d) {
  require_radius(R);
  const double dc = std::clamp(d, -R, R);
  return R * R * std::acos(dc / R) - dc * std::sqrt(R * R - dc * dc);
}

double segment_centroid_depth(double R, double d) {
  const double dc = std::clamp(d, -R, R);
  const double a = segment_area(R, dc);
  if (a <= 0.0) return R;
  const double q = R * R - dc * dc;
  return 2.0 / 3.0 * q * std::sqrt(q) / a;
}

namespace {
// The water plane z = η + slope (x − x_ref), x_ref the sphere centre's x at θ = 0: unit upward
// normal N and a point p0 on it; N·(p − p0) is the height of p above the plane.
struct Plane {
  Eigen::Vector3d normal, point;
  Plane(const geometry::DeviceGeometry& g, double eta, double slope)
      : normal(Eigen::Vector3d(-slope, 0.0, 1.0).normalized()),
        point(g.sphere_centre.x(), 0.0, eta) {}
};
}  // namespace

bool submerged_by_cap(const geometry::DeviceGeometry& g, double theta, double eta, Submerged& out,
                      double slope) {
  const Plane plane(g, eta, slope);
  const Eigen::Vector3d& n = plane.normal;
  const Eigen::Vector3d c = g.rotate(g.sphere_centre, theta);
  const Eigen::Vector3d a = g.float_axis(theta);
  const double R = g.radius;
  const double d = n.dot(c - plane.point);  // centre height above the plane
  const double na = n.dot(a);
  const double sin_tilt = std::sqrt(std::max(0.0, 1.0 - na * na));  // axis against the normal
  // The cap below the plane stays inside the lower hemisphere iff the hemisphere's rim is dry:
  // its lowest point (relative to the plane) c − R sin(tilt) N⊥ lies above it, axis pointing up.
  if (!(na > 0.0) || d < R * sin_tilt) return false;
  if (g.is_2d()) {
    out.volume = segment_area(R, d);
    out.centroid = c - segment_centroid_depth(R, d) * n;
  } else {
    out.volume = cap_volume(R, d);
    out.centroid = c - cap_centroid_depth(R, d) * n;
  }
  return true;
}

namespace {
// The float at pose θ against the water plane (normal N through p0), in its own frame: a body
// point c + s a + y (y ⊥ a) is wet when s a_N + y·w <= e, with a_N = N·a, w = N − a_N a (|w| = sin
// of the tilt against the plane), e = N·(p0 − c) (a_N is stored as az). A slice at
// axial s is a disc (3D) or a chord (2D) of half-width r(s) (sqrt(R² − s²) on the sphere, R on the
// cylinder), wet where y·m <= δ(s) = (e − s a_z)/|w|, m = w/|w|.
struct SlicedPose {
  double R, Hc, e, az, wn;
  bool tilted;
  Eigen::Vector3d c, a, m;
  std::vector<double> cuts;  // sorted axial breakpoints: ends, joint, water-line tangencies

  SlicedPose(const geometry::DeviceGeometry& g, double theta, double eta, double slope)
      : R(g.radius), Hc(g.cylinder_height) {
    const Plane plane(g, eta, slope);
    c = g.rotate(g.sphere_centre, theta);
    a = g.float_axis(theta);
    e = plane.normal.dot(plane.point - c);
    az = plane.normal.dot(a);
    const Eigen::Vector3d w = plane.normal - az * a;
    wn = w.norm();
    tilted = wn > 1e-13;
    m = tilted ? Eigen::Vector3d(w / wn) : Eigen::Vector3d::Zero();
    cuts = {-R, 0.0, Hc};
    auto add = [&](double s) {
      if (std::isfinite(s) && s > -R && s < Hc) cuts.push_back(s);
    };
    if (!tilted) {
      add(e / az);  // |a_z| = 1 here
    } else {
      if (e * e < R * R) {  // δ = ±r on the sphere: (e − s a_z)² = |w|²(R² − s²)
        const double root = wn * std::sqrt(R * R - e * e);
        for (double s : {e * az - root, e * az + root})
          if (s < 0.0) add(s);
      }
      if (std::abs(az) > 1e-13)  // δ = ±R on the cylinder
        for (double s : {(e - R * wn) / az, (e + R * wn) / az})
          if (s > 0.0) add(s);
    }
    std::sort(cuts.begin(), cuts.end());
  }
  double radius_at(double s) const { return s < 0.0 ? std::sqrt(std::max(0.0, R * R - s * s)) : R; }
  double delta(double s) const { return (e - s * az) / wn; }
  // 0 empty, 1 cut by the water line, 2 fully wet (at a point strictly inside a sub-interval)
  int state(double s) const {
    const double r = radius_at(s);
    if (!tilted) return s * az <= e ? 2 : 0;
    const double d = delta(s);
    return d >= r ? 2 : (d > -r ? 1 : 0);
  }
  // (∫ area ds, ∫ area s ds, ∫ moment along m ds) -> volume and centroid
  Submerged result(const Eigen::Vector3d& sum) const {
    Submerged out;
    out.volume = sum[0];
    out.centroid = sum[0] > 0.0 ? Eigen::Vector3d(c + (sum[1] * a + sum[2] * m) / sum[0]) : c;
    return out;
  }
};
}  // namespace

Submerged submerged_by_slices(const geometry::DeviceGeometry& g, double theta, double eta,
                              double slope) {
  const SlicedPose pose(g, theta, eta, slope);
  const bool two_d = g.is_2d();
  // Per slice: (wet area or chord length, same times s, first moment along m).
  auto slice = [&](double s) -> Eigen::Vector3d {
    const double r = pose.radius_at(s);
    double area = 0.0, mom = 0.0;
    const int st = pose.state(s);
    if (st == 2) {
      area = two_d ? 2.0 * r : pi * r * r;
    } else if (st == 1) {
      const double delta = pose.delta(s);
      if (two_d) {
        area = delta + r;
        mom = 0.5 * (delta * delta - r * r);
      } else {
        const double q = std::sqrt(std::max(0.0, r * r - delta * delta));
        area = pi * r * r - (r * r * std::acos(std::clamp(delta / r, -1.0, 1.0)) - delta * q);
        mom = -2.0 / 3.0 * q * q * q;
      }
    }
    return {area, area * s, mom};
  };
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i + 1 < pose.cuts.size(); ++i)
    if (pose.cuts[i + 1] > pose.cuts[i])
      sum += tanh_sinh().integrate(pose.cuts[i], pose.cuts[i + 1], slice);
  return pose.result(sum);
}

Submerged submerged_section_closed_form(const geometry::DeviceGeometry& g, double theta, double eta,
                                        double slope) {
  if (!g.is_2d())
    throw HydrostaticsError("hydrostatics: the closed-form section integral is for 2D floats");
  const SlicedPose pose(g, theta, eta, slope);
  const double R = g.radius;
  // Antiderivatives on the disc part, r = sqrt(R² − s²): ∫ r ds and ∫ s r ds.
  auto G0 = [R](double s) {
    const double q = std::sqrt(std::max(0.0, R * R - s * s));
    return 0.5 * (s * q + R * R * std::asin(std::clamp(s / R, -1.0, 1.0)));
  };
  auto G1 = [R](double s) {
    const double q = std::max(0.0, R * R - s * s);
    return -q * std::sqrt(q) / 3.0;
  };
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i + 1 < pose.cuts.size(); ++i) {
    const double s0 = pose.cuts[i], s1 = pose.cuts[i + 1];
    if (!(s1 > s0)) continue;
    const int st = pose.state(0.5 * (s0 + s1));
    if (st == 0) continue;
    const bool disc = s1 <= 0.0;  // the joint s = 0 is always a cut
    auto P = [&](int k) { return (std::pow(s1, k + 1) - std::pow(s0, k + 1)) / (k + 1); };
    const double r0 = disc ? G0(s1) - G0(s0) : R * P(0);  // ∫ r
    const double r1 = disc ? G1(s1) - G1(s0) : R * P(1);  // ∫ s r
    if (st == 2) {
      sum += Eigen::Vector3d(2.0 * r0, 2.0 * r1, 0.0);
    } else {  // chord from −r to δ(s), δ linear: exact integrals from its end values, no
              // cancellation when the plane is nearly square to the axis (δ steep)
      const double h = s1 - s0, d0 = pose.delta(s0), d1 = pose.delta(s1);
      const double i_d = 0.5 * h * (d0 + d1);
      const double i_sd = h * (2.0 * s0 * d0 + s0 * d1 + s1 * d0 + 2.0 * s1 * d1) / 6.0;
      const double i_dd = h * (d0 * d0 + d0 * d1 + d1 * d1) / 3.0;
      const double r2 = R * R * P(0) - (disc ? P(2) : 0.0);  // ∫ r²
      sum += Eigen::Vector3d(i_d + r0, i_sd + r1, 0.5 * (i_dd - r2));
    }
  }
  return pose.result(sum);
}

Hydrostatics::Hydrostatics(const geometry::DeviceGeometry& geometry, double rho, double g)
    : geometry_(geometry), rho_(rho), g_(g) {
  try {
    geometry_.validate();
  } catch (const geometry::GeometryError& e) {
    throw HydrostaticsError(std::string("hydrostatics: ") + e.what());
  }
  if (!(rho > 0.0) || !std::isfinite(rho))
    throw HydrostaticsError(fmt::format("hydrostatics: water density {} must be > 0", rho));
  if (!(g > 0.0) || !std::isfinite(g))
    throw HydrostaticsError(fmt::format("hydrostatics: gravity {} must be > 0", g));
}

Submerged Hydrostatics::submerged(double theta, double eta, double slope) const {
  Submerged s;
  if (submerged_by_cap(geometry_, theta, eta, s, slope)) return s;
  if (geometry_.is_2d()) return submerged_section_closed_form(geometry_, theta, eta, slope);
  return submerged_by_slices(geometry_, theta, eta, slope);
}

double Hydrostatics::buoyancy_moment(double theta, double eta, double slope) const {
  const Submerged s = submerged(theta, eta, slope);
  if (s.volume <= 0.0) return 0.0;
  // p = ρ g (plane height − z) has the uniform gradient ρ g (slope, 0, −1): the force
  // −∫∇p dV = ρ g V (−slope, 0, 1) acts through the wet centroid b; its virtual work per unit
  // pitch is F·db/dθ, db/dθ = lift_sign (−(z_b − z_h), 0, x_b − x_h).
  const double dx = s.centroid.x() - geometry_.hinge.x(), dz = s.centroid.z() - geometry_.hinge.z();
  return rho_ * g_ * s.volume * geometry_.lift_sign() * (dx + slope * dz);
}

double Hydrostatics::gravity_moment(double theta) const {
  const Eigen::Vector3d cog = geometry_.rotate(geometry_.cog, theta);
  return -geometry_.mass * g_ * geometry_.lift_sign() * (cog.x() - geometry_.hinge.x());
}

double Hydrostatics::moment(double theta, double eta, double slope) const {
  return gravity_moment(theta) + buoyancy_moment(theta, eta, slope);
}

double Hydrostatics::stiffness(double theta) const {
  // Central difference; M is smooth (C1 where the water line crosses the sphere/cylinder joint).
  const double h = 1e-6;
  return -(moment(theta + h) - moment(theta - h)) / (2.0 * h);
}

double Hydrostatics::equilibrium_angle() const {
  // Walk out from θ = 0 in both directions to the first sign change from + (below) to −.
  const double step = 0.005, limit = 0.5 * pi;
  double lo = 0.0, hi = 0.0;
  bool found = false;
  const double m0 = moment(0.0);
  if (m0 == 0.0) return 0.0;
  if (m0 > 0.0) {  // net lift: the root lies above
    double prev = 0.0;
    for (double t = step; t <= limit; t += step) {
      if (moment(t) <= 0.0) {
        lo = prev, hi = t, found = true;
        break;
      }
      prev = t;
    }
  } else {
    double prev = 0.0;
    for (double t = -step; t >= -limit; t -= step) {
      if (moment(t) >= 0.0) {
        lo = t, hi = prev, found = true;
        break;
      }
      prev = t;
    }
  }
  if (!found)
    throw HydrostaticsError(
        "hydrostatics: no still-water equilibrium within ±90° (the float cannot float on this "
        "arm)");
  // Bisection to round-off: M(lo) > 0 > M(hi).
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (moment(mid) > 0.0)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace wec::rom
