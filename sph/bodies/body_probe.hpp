#pragma once
// [[probes]] kind = "body", body = NAME: the series of one body's motion (θ, X_c, PTO power,
// holding load, ...) and the fluid load on it, as channels NAME.CHANNEL.
#include "sph/probes/probe.hpp"

namespace wec::sph {

class BodyProbe final : public Probe {
 public:
  BodyProbe(std::string body, std::size_t index, std::vector<BodyChannel> channels)
      : body_(std::move(body)), index_(index), channels_(std::move(channels)) {}
  std::vector<ProbeChannel> channels() const override;
  void measure(const Simulation& sim, std::vector<double>& values) const override;

 private:
  std::string body_;
  std::size_t index_;  // in Simulation::bodies()
  std::vector<BodyChannel> channels_;
};

}  // namespace wec::sph
