#pragma once
// The pitch equation of the float about its hinge (docs/DESIGN.md, ROM):
// (I_axis + I_added) θ'' = M_hs − ΔK (θ−θ_eq) + M_exc [+ M_fk] − M_rad − B_q θ'|θ'|
//                          − C r² θ' − K_pto (θ−θ_eq) [+ M_end-stop]
// Only the terms the fidelity level asks for are evaluated. The state is
// [θ, θ', radiation states..., then accumulators]: the work of the excitation, the PTO, the
// radiation and the viscous damping, and the first Fourier coefficients of θ − θ_eq at the
// representative frequency, so means over whole periods are exact integrals.
#include <memory>
#include <vector>

#include "rom/cvode_integrator.hpp"
#include "rom/device_file.hpp"
#include "rom/excitation.hpp"
#include "rom/fidelity.hpp"
#include "rom/hydrostatics.hpp"
#include "rom/pto.hpp"
#include "rom/radiation.hpp"
#include "rom/uniform_table.hpp"

namespace wec::rom {

struct Moments {
  double hydrostatic = 0, excitation = 0, froude_krylov = 0, radiation = 0, viscous = 0,
         pto_damping = 0, pto_spring = 0, end_stop = 0;
};

class PitchModel : public OdeSystem {
 public:
  // Accumulator offsets after the dynamic states.
  enum Accumulator {
    kExcitationWork,
    kPtoWork,
    kRadiationWork,
    kViscousWork,
    kPtoSupplied,  // ∫ max(0, −M_pto θ') dt: the work the PTO puts into the float
    kFourierCos,
    kFourierSin,
    kAccumulators
  };

  // `memory` is used when the fidelity asks for radiation memory; fitted here when null.
  PitchModel(const Device& device, const Fidelity& fidelity, Excitation excitation,
             std::shared_ptr<const RadiationStateSpace> memory = nullptr);

  void set_damping(double C) { C_ = C; }  // PTO coefficient in the PTO's units
  double damping() const { return C_; }
  void set_pto_stiffness(double K_pto) { pto_.set_stiffness(K_pto); }  // N·m/rad about θ_eq
  double pto_stiffness() const { return pto_.spec().stiffness; }

  std::size_t size() const override { return dynamic_states_ + kAccumulators; }
  bool rhs(double t, const double* y, double* dydt) const override;
  std::size_t quadratures() const override { return kAccumulators; }
  double atol_scale(std::size_t i) const override;

  std::vector<double> initial_state() const;  // at rest at θ_eq, accumulators zero
  Moments moments(double t, const double* y) const;
  double absorbed_power(const double* y) const;  // C r(θ)² θ'²
  double pto_force(const double* y) const { return pto_.force(y[0], y[1], C_); }
  double pto_stroke(const double* y) const { return pto_.stroke(y[0]); }
  std::size_t accumulator(Accumulator a) const { return dynamic_states_ + a; }

  double theta_eq() const { return theta_eq_; }
  double still_water_moment(double theta) const;  // M_hs(θ, 0) − ΔK (θ − θ_eq), tabulated
  double hydrostatic_stiffness() const { return K_; }  // at θ_eq, the added stiffness ΔK included
  double total_inertia() const { return inertia_; }
  // An estimate of the largest |eigenvalue| of the dynamics at θ_eq, 1/s: the decay rate of the
  // linear damping (B + C r²)/I plus the hydrostatic natural frequency, with the end stops' c/I
  // and sqrt(k/I) added (the dynamics inside a stop), or a radiation-memory section's rate where
  // higher; it chooses between the explicit and the BDF integrator (stiffness).
  double fastest_rate() const;
  const Fidelity& fidelity() const { return fidelity_; }
  const Excitation& excitation() const { return excitation_; }
  const Pto& pto() const { return pto_; }
  const Device& device() const { return device_; }
  std::shared_ptr<const RadiationStateSpace> memory() const { return memory_; }

 private:
  Device device_;
  Fidelity fidelity_;
  Excitation excitation_;
  Hydrostatics hydrostatics_;
  UniformTable still_water_moment_;  // M_hs(θ) tabulated around θ_eq (exact call outside)
  double theta_eq_, K_, dM_deta_;
  Pto pto_;
  std::shared_ptr<const RadiationStateSpace> memory_;
  ConstantRadiation constant_{0, 0};
  double inertia_;  // I_axis + I_a(ω) or I_axis + I_∞
  std::size_t dynamic_states_;
  double C_ = 0.0;
};

}  // namespace wec::rom
