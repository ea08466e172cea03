#pragma once
// Test helper: run a scene file for a while and keep its probe series in memory.
#include <omp.h>

#include <fstream>
#include <functional>
#include <sstream>
#include <string>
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
