#include "common/pto/end_stop.hpp"

#include <gtest/gtest.h>

using wec::pto::end_stop_moment;
using wec::pto::EndStops;

TEST(EndStop, SpringAndDamperBeyondAStopOnly) {
  const EndStops s{{-0.2, 0.3}, 1000.0, 50.0};
  EXPECT_EQ(end_stop_moment(s, 0.0, 5.0), 0.0);
  EXPECT_EQ(end_stop_moment(s, 0.3, 5.0), 0.0);  // on the stop, not beyond it
  EXPECT_EQ(end_stop_moment(s, -0.2, -5.0), 0.0);
  EXPECT_NEAR(end_stop_moment(s, 0.31, 1.0), -1000.0 * 0.01 - 50.0, 1e-9);
  EXPECT_NEAR(end_stop_moment(s, -0.22, -1.0), 1000.0 * 0.02 + 50.0, 1e-9);
  // the damper of an arm leaving the stop fast would pull it back: a stop only pushes
  EXPECT_EQ(end_stop_moment(s, 0.31, -1.0), 0.0);
  EXPECT_NEAR(end_stop_moment(s, 0.31, -0.1), -10.0 + 5.0, 1e-9);
  EXPECT_EQ(end_stop_moment(s, -0.22, 1.0), 0.0);
}

TEST(EndStop, ElasticStopIsTheRomsFormerSpring) {
  // c = 0: exactly the ROM's former −k (θ − θ_stop), whatever the rate's sign
  const EndStops s{{-0.2, 0.3}, 1234.5, 0.0};
  for (double w : {-3.0, 0.0, 3.0}) {
    EXPECT_EQ(end_stop_moment(s, 0.35, w), -1234.5 * (0.35 - 0.3));
    EXPECT_EQ(end_stop_moment(s, -0.25, w), -1234.5 * (-0.25 - -0.2));
  }
}
