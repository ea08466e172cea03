#pragma once
// Power take-off on a hinge (seed Eqs. 6-8): a linear damper along the cylinder between a point
// on the support and a point on the arm, F = −C v_r with v_r = dX_c/dt = X_c'(θ) θ'; or a rotary
// damper M = −C θ'. Optional linear rotational stiffness and end stops (the spring-damper law of
// common/pto/end_stop.hpp, the ROM's too).
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "common/pto/end_stop.hpp"

namespace wec::sph {

struct PtoSpec {
  enum class Kind { None, Linear, Rotary };
  Kind kind = Kind::None;
  double damping = 0.0;  // C: N·s/m (linear) or N·m·s/rad (rotary); per metre of width in 2D
  Eigen::Vector3d support = Eigen::Vector3d::Zero();    // linear: fixed cylinder end
  Eigen::Vector3d arm_point = Eigen::Vector3d::Zero();  // linear: arm end at θ = 0
  double stiffness = 0.0;                  // N·m/rad: M = −K (θ − stiffness_angle)
  double stiffness_angle = 0.0;            // rad
  std::optional<pto::EndStops> end_stops;  // [θmin, θmax] rad, stiffness, damping
};

class Pto {
 public:
  // `hinge` and the unit `axis` define θ (right-handed about the axis).
  Pto(const PtoSpec& spec, const Eigen::Vector3d& hinge, const Eigen::Vector3d& axis);
  const PtoSpec& spec() const { return spec_; }
  bool linear() const { return spec_.kind == PtoSpec::Kind::Linear; }
  // Cylinder length X_c(θ) = |arm point(θ) − support| and lever dX_c/dθ (m/rad); 0 unless linear.
  double length(double theta) const;
  double lever(double theta) const;
  // Damping about the hinge axis, N·m·s/rad: C X_c'(θ)² (linear) or C (rotary).
  double rotational_damping(double theta) const;
  // Cylinder (linear) or angular (rotary) velocity, the damper force/moment −C v_r, power C v_r².
  double relative_velocity(double theta, double omega) const;
  double force(double theta, double omega) const;
  double power(double theta, double omega) const;
  double spring_moment(double theta) const;
  // Moment of the end stops about the axis, N·m (0 between them or without stops).
  double end_stop_moment(double theta, double omega) const;

 private:
  Eigen::Vector3d arm_point(double theta) const;
  PtoSpec spec_;
  Eigen::Vector3d hinge_, axis_;
};

// Mean of a sampled series over the last `periods` whole periods ending at the last sample
// (trapezoidal rule, linear interpolation at the window start). Throws if the series is shorter.
double mean_over_last_periods(const std::vector<double>& time, const std::vector<double>& value,
                              double period, int periods);
// ∫ value dt over the whole series (trapezoidal rule).
double time_integral(const std::vector<double>& time, const std::vector<double>& value);

}  // namespace wec::sph
