#pragma once
// Test helper: run a scene file for a while and keep its probe series in memory.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "sph/scene/scene.hpp"

namespace wec::sph::scenetest {

// The whole text of a file (a case to edit before loading it).
inline std::string read_text(const std::string& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string case_file(const std::string& name) {
  return std::string(WECSPH_SOURCE_DIR) + "/cases/" + name;
}

struct Series {
  std::vector<ProbeChannel> channels;
  std::vector<double> time;
  std::vector<std::vector<double>> rows;
  std::vector<double> column(const std::string& name) const {
    std::size_t k = 0;
    while (k < channels.size() && channels[k].name != name) ++k;
    std::vector<double> out;
    for (const auto& r : rows) out.push_back(r.at(k));
    return out;
  }
};

// ctest runs two tests at a time on two cores: each SPH test uses one thread (the thread-count
// test sets its own), restoring the previous setting when it ends.
class SingleThread {
 public:
  SingleThread() : before_(omp_get_max_threads()) { omp_set_num_threads(1); }
  ~SingleThread() { omp_set_num_threads(before_); }
  SingleThread(const SingleThread&) = delete;
  SingleThread& operator=(const SingleThread&) = delete;

 private:
  int before_;
};

// Steps `scene` until `end` (s), recording a probe row every `interval` (s); `each_step` runs
// after every step (checks that must hold at all times).
inline Series run(Scene& scene, double end, double interval,
                  const std::function<void(const Simulation&)>& each_step = {}) {
  Series s;
  s.channels = scene.probes.channels();
  Simulation& sim = *scene.simulation;
  double next = sim.time();
  while (true) {
    if (sim.time() >= next - 1e-12) {
      s.time.push_back(sim.time());
      s.rows.push_back(scene.probes.measure(sim));
      next += interval;
    }
    if (sim.time() >= end) break;
    sim.step();
    if (each_step) each_step(sim);
  }
  return s;
}

// The state after `steps` steps of the scene `make` builds, on `threads` threads (restoring the
// thread count), and the check that two such states are bit-identical in the fields named.
inline SimulationState state_after(const std::function<Scene()>& make, int steps, int threads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  Scene s = make();
  EXPECT_GT(s.simulation->particles().size(), 8192u);  // the threaded paths run
  for (int k = 0; k < steps; ++k) s.simulation->step();
  omp_set_num_threads(before);
  return s.simulation->save();
}
// Two scenes from `make`: the first steps `steps` times, the second is restored from its state,
// then both step `steps` more (a resumed run must repeat the uninterrupted one).
inline std::pair<Scene, Scene> uninterrupted_and_resumed(const std::function<Scene()>& make,
                                                         int steps) {
  std::pair<Scene, Scene> runs{make(), make()};
  for (int k = 0; k < steps; ++k) runs.first.simulation->step();
  runs.second.simulation->restore(runs.first.simulation->save());
  for (int k = 0; k < steps; ++k) {
    runs.first.simulation->step();
    runs.second.simulation->step();
  }
  return runs;
}
inline void expect_bit_identical(const SimulationState& a, const SimulationState& b,
                                 const std::vector<std::string>& fields) {
  for (const auto& f : fields) EXPECT_EQ(a.reals.at(f), b.reals.at(f)) << f;
}

// max |a - b| relative to the range of a
inline double relative_gap(const std::vector<double>& a, const std::vector<double>& b) {
  const auto [lo, hi] = std::minmax_element(a.begin(), a.end());
  double gap = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    gap = std::max(gap, std::abs(a[k] - b[k]));
  return gap / std::max(*hi - *lo, 1e-300);
}

// Damped period and damping ratio of a decaying oscillation from its first `half_cycles`
// half-cycles: the spacing of its extrema and the decrement of successive extremum-to-extremum
// swings (which does not need the rest angle).
struct Decay {
  double period = 0.0, zeta = 0.0;
};
inline Decay decay_of(const std::vector<double>& t, const std::vector<double>& x, int half_cycles) {
  std::vector<double> te, xe;
  for (std::size_t k = 1; k + 1 < x.size() && static_cast<int>(te.size()) <= half_cycles; ++k)
    if ((x[k] - x[k - 1]) * (x[k + 1] - x[k]) < 0.0) {
      // the extremum of the parabola through the three samples
      const double a = 0.5 * (x[k + 1] - 2.0 * x[k] + x[k - 1]);
      const double b = 0.5 * (x[k + 1] - x[k - 1]);
      const double s = a != 0.0 ? -b / (2.0 * a) : 0.0;
      te.push_back(t[k] + s * (t[k + 1] - t[k]));
      xe.push_back(x[k] + b * s + a * s * s);
    }
  Decay d;
  if (te.size() < 3) return d;
  const std::size_t m = te.size() - 1;
  d.period = 2.0 * (te[m] - te[0]) / static_cast<double>(m);
  double delta = 0.0;  // log decrement per period, from swings one half-cycle apart
  for (std::size_t k = 0; k + 2 < te.size(); ++k)
    delta += 2.0 * std::log(std::abs(xe[k + 1] - xe[k]) / std::abs(xe[k + 2] - xe[k + 1]));
  delta /= static_cast<double>(te.size() - 2);
  d.zeta = delta / std::sqrt(4.0 * M_PI * M_PI + delta * delta);
  return d;
}

// Fluid particles inside the tank interior (walls are dp/2 outside each face; `margin` allows a
// particle to sit that close to a face). Returns the number of fluid particles outside.
inline std::size_t fluid_outside_tank(const Scene& scene, double margin, bool open_top = true) {
  const auto& p = scene.simulation->particles();
  const int dim = p.dim;
  std::size_t outside = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.is_fluid(i)) continue;
    for (int d = 0; d < dim; ++d) {
      const double x = p.position[i * dim + d];
      const bool top = d == dim - 1;
      if (x < scene.tank.lower[d] - margin ||
          (!(top && open_top) && x > scene.tank.upper[d] + margin)) {
        ++outside;
        break;
      }
    }
  }
  return outside;
}

}  // namespace wec::sph::scenetest
