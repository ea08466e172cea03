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
  static constexpr double step = 1.0 / 12.0;
  static constexpr int n = 40;  // t up to n*step = 3.33: weights below 1e-16 beyond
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

void require_unit_range(double R, double d) {
  if (!(R > 0.0)) throw HydrostaticsError(fmt::format("hydrostatics: radius {} must be > 0", R));
  (void)d;
}
}  // namespace

double cap_volume(double R, double d) {
  require_unit_range(R, d);
  const double h = std::clamp(R - d, 0.0, 2.0 * R);
  return pi * h * h * (3.0 * R - h) / 3.0;
}

double cap_centroid_depth(double R, double d) {
  const double h = std::clamp(R - d, 0.0, 2.0 * R);
  if (h <= 0.0) return R;  // the limit: a vanishing cap sits at the bottom
  return 3.0 * (2.0 * R - h) * (2.0 * R - h) / (4.0 * (3.0 * R - h));
}

double segment_area(double R, double d) {
  require_unit_range(R, d);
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

bool submerged_by_cap(const geometry::DeviceGeometry& g, double theta, double eta, Submerged& out) {
  const Eigen::Vector3d c = g.rotate(g.sphere_centre, theta);
  const Eigen::Vector3d a = g.float_axis(theta);
  const double R = g.radius;
  const double d = c.z() - eta;  // centre height above the plane
  const double sin_tilt = std::sqrt(std::max(0.0, 1.0 - a.z() * a.z()));
  // The cap {z < η} stays inside the lower hemisphere iff the hemisphere's rim is dry:
  // its lowest point c − R sin(tilt) ẑ lies above the plane (and the axis points up).
  if (!(a.z() > 0.0) || d < R * sin_tilt) return false;
  const Eigen::Vector3d down(0.0, 0.0, -1.0);
  if (g.is_2d()) {
    out.volume = segment_area(R, d);
    out.centroid = c + segment_centroid_depth(R, d) * down;
  } else {
    out.volume = cap_volume(R, d);
    out.centroid = c + cap_centroid_depth(R, d) * down;
  }
  return true;
}

Submerged submerged_by_slices(const geometry::DeviceGeometry& g, double theta, double eta) {
  const double R = g.radius, Hc = g.cylinder_height;
  const bool two_d = g.is_2d();
  const Eigen::Vector3d c = g.rotate(g.sphere_centre, theta);
  const Eigen::Vector3d a = g.float_axis(theta);
  // A body point c + s a + y (y ⊥ a) is wet when s a_z + y·w <= e, w = ẑ − a_z a (|w| = sin tilt).
  const double e = eta - c.z();
  const double az = a.z();
  const Eigen::Vector3d w = Eigen::Vector3d::UnitZ() - az * a;
  const double wn = w.norm();
  const bool tilted = wn > 1e-13;
  const Eigen::Vector3d m = tilted ? Eigen::Vector3d(w / wn) : Eigen::Vector3d::Zero();

  // Per slice at axial s: (wet area or length, same times s, first moment along m).
  auto slice = [&](double s) -> Eigen::Vector3d {
    const double r = s < 0.0 ? std::sqrt(std::max(0.0, R * R - s * s)) : R;
    double area = 0.0, mom = 0.0;
    if (!tilted) {
      if (s * az <= e) area = two_d ? 2.0 * r : pi * r * r;
    } else {
      const double delta = (e - s * az) / wn;  // wet part of the slice: y·m <= delta
      if (delta >= r) {
        area = two_d ? 2.0 * r : pi * r * r;
      } else if (delta > -r) {
        if (two_d) {
          area = delta + r;
          mom = 0.5 * (delta * delta - r * r);
        } else {
          const double q = std::sqrt(std::max(0.0, r * r - delta * delta));
          area = pi * r * r - (r * r * std::acos(delta / r) - delta * q);
          mom = -2.0 / 3.0 * q * q * q;
        }
      }
    }
    return {area, area * s, mom};
  };

  // Split the axial range at every kink of the integrand.
  std::vector<double> cuts = {-R, 0.0, Hc};
  auto add = [&](double s) {
    if (std::isfinite(s) && s > -R && s < Hc) cuts.push_back(s);
  };
  if (!tilted) {
    if (std::abs(az) > 0.5) add(e / az);
  } else {
    if (e * e < R * R) {
      const double root = wn * std::sqrt(R * R - e * e);
      for (double s : {e * az - root, e * az + root})
        if (s < 0.0) add(s);
    }
    if (std::abs(az) > 1e-13)
      for (double s : {(e - R * wn) / az, (e + R * wn) / az})
        if (s > 0.0) add(s);
  }
  std::sort(cuts.begin(), cuts.end());
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
    if (cuts[i + 1] > cuts[i]) sum += tanh_sinh().integrate(cuts[i], cuts[i + 1], slice);

  Submerged out;
  out.volume = sum[0];
  if (out.volume > 0.0)
    out.centroid = c + (sum[1] * a + sum[2] * m) / sum[0];
  else
    out.centroid = c;
  return out;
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

Submerged Hydrostatics::submerged(double theta, double eta) const {
  Submerged s;
  if (submerged_by_cap(geometry_, theta, eta, s)) return s;
  return submerged_by_slices(geometry_, theta, eta);
}

double Hydrostatics::buoyancy_moment(double theta, double eta) const {
  const Submerged s = submerged(theta, eta);
  if (s.volume <= 0.0) return 0.0;
  // A vertical force F at point p has virtual work F·dp/dθ = F (lift_sign)(p_x − hinge_x).
  return rho_ * g_ * s.volume * geometry_.lift_sign() * (s.centroid.x() - geometry_.hinge.x());
}

double Hydrostatics::gravity_moment(double theta) const {
  const Eigen::Vector3d cog = geometry_.rotate(geometry_.cog, theta);
  return -geometry_.mass * g_ * geometry_.lift_sign() * (cog.x() - geometry_.hinge.x());
}

double Hydrostatics::moment(double theta, double eta) const {
  return gravity_moment(theta) + buoyancy_moment(theta, eta);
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
