#include <stdexcept>

#include "sph/probes/probe.hpp"

namespace wec::sph {

std::vector<ProbeChannel> ProbeSet::channels() const {
  std::vector<ProbeChannel> out;
  for (const auto& p : probes_)
    for (auto& c : p->channels()) out.push_back(std::move(c));
  return out;
}

std::vector<double> ProbeSet::measure(const Simulation& sim) const {
  std::vector<double> values;
  for (const auto& p : probes_) p->measure(sim, values);
  return values;
}

std::size_t ProbeSet::index(const std::string& channel) const {
  const auto all = channels();
  for (std::size_t k = 0; k < all.size(); ++k)
    if (all[k].name == channel) return k;
  throw std::out_of_range("ProbeSet: no channel named '" + channel + "'");
}

}  // namespace wec::sph
