#pragma once
// A probe measures one or more series channels from the current state of a simulation. Probes
// only read; sums run in a fixed order so that values do not depend on the thread count.
#include <memory>
#include <string>
#include <vector>

#include "sph/core/simulation.hpp"

namespace wec::sph {

struct ProbeChannel {
  std::string name, units;
};

class Probe {
 public:
  virtual ~Probe() = default;
  virtual std::vector<ProbeChannel> channels() const = 0;
  // Appends one value per channel, in channels() order.
  virtual void measure(const Simulation& sim, std::vector<double>& values) const = 0;
};

// All the probes of a run, measured together: one row per output time.
class ProbeSet {
 public:
  void add(std::unique_ptr<Probe> probe) { probes_.push_back(std::move(probe)); }
  std::vector<ProbeChannel> channels() const;
  std::vector<double> measure(const Simulation& sim) const;
  // Index of a channel by name; throws std::out_of_range if absent.
  std::size_t index(const std::string& channel) const;
  bool empty() const { return probes_.empty(); }

 private:
  std::vector<std::unique_ptr<Probe>> probes_;
};

}  // namespace wec::sph
