#include "sph/bodies/body_probe.hpp"

namespace wec::sph {

std::vector<ProbeChannel> BodyProbe::channels() const {
  std::vector<ProbeChannel> out;
  for (const auto& c : channels_) out.push_back({body_ + "." + c.name, c.units});
  return out;
}

void BodyProbe::measure(const Simulation& sim, std::vector<double>& values) const {
  const auto v = sim.bodies().at(index_).motion->channel_values();
  values.insert(values.end(), v.begin(), v.end());
}

}  // namespace wec::sph
