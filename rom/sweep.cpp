#include "rom/sweep.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "common/input/parameter_dictionary.hpp"

namespace wec::rom {

SweepVariable parse_sweep_variable(const std::string& n) {
  if (n == "C") return SweepVariable::C;
  if (n == "T") return SweepVariable::T;
  if (n == "H") return SweepVariable::H;
  if (n == "D") return SweepVariable::D;
  throw std::invalid_argument("sweep variable '" + n + "' unknown (C, T, H, D)");
}

const char* sweep_variable_name(SweepVariable v) {
  switch (v) {
    case SweepVariable::C:
      return "C";
    case SweepVariable::T:
      return "T";
    case SweepVariable::H:
      return "H";
    case SweepVariable::D:
      return "D";
  }
  return "?";
}

std::vector<SweepPoint> sweep(const Device& device, const Fidelity& fidelity,
                              const SweepOptions& o) {
  std::vector<SweepPoint> out(o.values.size());
  const double D0 = device.diameter();
  // the radiation fit depends on the device only: once, unless the device is rescaled
  std::shared_ptr<const RadiationStateSpace> memory;
  if (fidelity.radiation_memory && o.variable != SweepVariable::D)
    memory = std::make_shared<const RadiationStateSpace>(fit_radiation(device.hydro));

  const long n = static_cast<long>(o.values.size());
#pragma omp parallel for schedule(dynamic)
  for (long i = 0; i < n; ++i) {
    SweepPoint& pt = out[static_cast<std::size_t>(i)];
    pt.value = o.values[static_cast<std::size_t>(i)];
    pt.H = o.H;
    pt.T = o.T;
    Device dev = device;
    if (o.variable == SweepVariable::T) pt.T = pt.value;
    if (o.variable == SweepVariable::H) pt.H = pt.value;
    if (o.variable == SweepVariable::D) {
      const double s = pt.value / D0;
      dev = device.scaled(s);
      if (o.scale_wave) {
        pt.H = o.H * s;
        pt.T = o.T * std::sqrt(s);
      }
    }
    pt.D = dev.diameter();
    try {
      const RegularPowerProblem p(dev, fidelity, pt.H, pt.T, o.regular, memory);
      const double r2 = p.linear().lever * p.linear().lever;
      pt.linear_C_opt = linear_optimal_damping(p.linear());
      const auto t0 = std::chrono::steady_clock::now();
      if (o.variable == SweepVariable::C || o.C > 0) {
        pt.C = o.variable == SweepVariable::C ? pt.value : o.C;
        pt.P = p.power(pt.C);
        pt.evaluations = 1;
      } else {
        OptimiseOptions oo = o.optimise;
        oo.centre = pt.linear_C_opt;
        const Optimum opt = optimise_damping([&](double C) { return p.power(C); }, oo);
        pt.C = opt.C_opt;
        pt.P = opt.P_opt;
        pt.evaluations = opt.evaluations;
        pt.multimodal = opt.multimodal;
        pt.at_bound = opt.at_bound;
      }
      pt.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      pt.C_rotational = pt.C * r2;
      const CaptureWidth cw = p.capture_width(pt.P);
      pt.cwr_deep = cw.cwr_deep;
      pt.cwr_finite = cw.cwr_finite;
    } catch (const std::exception& e) {
      pt.error = e.what();
      pt.P = pt.C = pt.cwr_deep = pt.cwr_finite = std::nan("");
    }
  }
  return out;
}

}  // namespace wec::rom
