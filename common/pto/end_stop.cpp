#include "common/pto/end_stop.hpp"

#include <algorithm>

namespace wec::pto {

double end_stop_moment(const EndStops& s, double theta, double theta_dot) {
  const auto [lo, hi] = s.theta;
  if (theta > hi) return std::min(-s.stiffness * (theta - hi) - s.damping * theta_dot, 0.0);
  if (theta < lo) return std::max(-s.stiffness * (theta - lo) - s.damping * theta_dot, 0.0);
  return 0.0;
}

}  // namespace wec::pto
