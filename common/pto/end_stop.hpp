#pragma once
// End stops of a hinged arm: the one law of the SPH hinge (sph/bodies/hinge_motion.cpp) and of
// the ROM's pitch equation (rom/pto.hpp), so that a spot-check with the stops touched compares
// one PTO. Beyond a stop, by the penetration δ (θ − θmax above the upper stop, θ − θmin below the
// lower), a linear spring and damper act about the hinge,
//   M = −k δ − c θ',
// and only push the arm back (M ≤ 0 beyond the upper stop, M ≥ 0 beyond the lower: a stop never
// pulls). c = 0 is an elastic stop (the arm leaves it at the rate it came); for an arm of inertia
// I alone, the critical c = 2 √(k I) sends it back at e⁻² ≈ 14% of that rate (the moment reaches
// 0 at ω_n t = 2, where δ' = −e⁻² θ'_0). tests/calibration/test_end_stop_equivalence.cpp checks
// that both solvers give the same impact for the same parameters.
#include <array>

namespace wec::pto {

struct EndStops {
  std::array<double, 2> theta{0.0, 0.0};  // [θmin, θmax], rad, absolute θ
  double stiffness = 0.0;                 // k, N·m/rad beyond a stop (per metre of width in 2D)
  double damping = 0.0;                   // c, N·m·s/rad beyond a stop (per metre of width in 2D)
};

// M about the hinge, N·m (0 between the stops).
double end_stop_moment(const EndStops& stops, double theta, double theta_dot);

}  // namespace wec::pto
