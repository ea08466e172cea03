// Results do not depend on the thread count: a short dam break with 1 and with 2 threads gives
// bit-identical series and particle states (per-particle gathers, ordered sums, no atomics).
#include <gtest/gtest.h>

#include <omp.h>

#include "tests/sph/scene_run.hpp"

using namespace wec::sph;

namespace {
struct Result {
  scenetest::Series series;
  std::vector<double> position, density;
};
Result run_with_threads(int threads,
                        const std::vector<std::string>& sets = {"domain.dp=0.0028575"}) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  Scene scene = load_scene(scenetest::case_file("dam_break_2d.toml"), sets);
  Result r;
  r.series = scenetest::run(scene, 0.04, 0.002);
  r.position = scene.simulation->particles().position;
  r.density = scene.simulation->particles().density;
  omp_set_num_threads(before);
  return r;
}
}  // namespace

TEST(ThreadIndependence, OneAndTwoThreadsAreBitIdentical) {
  const Result one = run_with_threads(1);
  const Result two = run_with_threads(2);
  ASSERT_EQ(one.series.rows.size(), two.series.rows.size());
  EXPECT_EQ(one.series.time, two.series.time);
  for (std::size_t k = 0; k < one.series.rows.size(); ++k)
    EXPECT_EQ(one.series.rows[k], two.series.rows[k]);
  EXPECT_EQ(one.position, two.position);
  EXPECT_EQ(one.density, two.density);
  // the run went somewhere: the front moved
  const auto front = one.series.column("front_x");
  EXPECT_GT(front.back(), front.front() + 0.005);
}

// mDBC's ghost-node list and boundary densities are per-particle gathers too
TEST(ThreadIndependence, OneAndTwoThreadsAreBitIdenticalWithMdbc) {
  const std::vector<std::string> sets{"domain.dp=0.0028575", "domain.boundary=mdbc"};
  const Result one = run_with_threads(1, sets);
  const Result two = run_with_threads(2, sets);
  EXPECT_EQ(one.position, two.position);
  EXPECT_EQ(one.density, two.density);
  const auto front = one.series.column("front_x");
  EXPECT_GT(front.back(), front.front() + 0.005);
}
