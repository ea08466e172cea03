#pragma once
// Mean absorbed power: integrate the pitch model over a schedule and take the mean of each
// energy flow over the averaging window (whole periods after the transient for regular waves,
// the record after the ramp for irregular seas); capture width ratio CWR = P / (D P_w) with the
// deep-water incident power the seed uses (its Eq. 9) and the finite-depth one.
#include <memory>
#include <vector>

#include "common/waves/wave_theory.hpp"
#include "rom/control.hpp"
#include "rom/cvode_integrator.hpp"
#include "rom/device_file.hpp"
#include "rom/fidelity.hpp"
#include "rom/linear_theory.hpp"
#include "rom/pitch_model.hpp"

namespace wec::rom {

struct Schedule {
  double average_from = 0;  // s
  double t_end = 0;         // s
  double check_dt = 0;      // s: θ extremes checked (and series sampled) at this interval
  bool record = false;      // keep the time series at check_dt
  // stop when |θ − θ_eq| passes this (the float capsizes or runs away, e.g. under a negative PTO
  // spring stronger than what the hydrostatics can restore at large angles)
  double runaway_excursion = 3.141592653589793;  // rad, π: half a turn about the hinge
};

struct TimeSeries {
  std::vector<double> t, theta, omega, eta, excitation, power;
};

// One time-domain run of the pitch equation: its power balance, response statistics and series
// (not `Simulation`, which names the SPH solver's class).
struct PitchRecord {
  double mean_power = 0;        // absorbed by the PTO, W
  double excitation_power = 0;  // work done by the waves (excitation + nonlinear FK), W
  double radiated_power = 0;    // W
  double viscous_power = 0;     // W
  double supplied_power = 0;    // mean of max(0, −M_pto θ'): what the PTO puts in, W
  double amplitude = 0;         // first harmonic of θ − θ_eq at the representative ω, rad
  double phase = 0;             // rad, relative to η = a cos ωt at the float
  double theta_min = 0, theta_max = 0;  // over the averaging window, rad
  // at the check_dt samples of the averaging window: largest |PTO force| (N, rotary N·m) and
  // |stroke| (m, rotary rad), RMS of θ − θ_eq, of the force and of the stroke
  double force_max = 0, stroke_max = 0;
  double pitch_rms = 0, force_rms = 0, stroke_rms = 0;
  double average_from = 0;  // start of the averaging window, s
  double duration = 0;      // averaging window, s
  bool runaway = false;     // stopped early: |θ − θ_eq| passed the schedule's runaway_excursion
  long steps = 0;
  TimeSeries series;
};

// With the explicit Runge–Kutta integrator or CVODE's BDF (Tolerances::method).
PitchRecord simulate(const PitchModel& model, const Schedule& schedule, const Tolerances& tol);
bool uses_runge_kutta(const PitchModel& model, const Tolerances& tol);

struct CaptureWidth {
  double incident_deep;    // W/m, ρ g² H² T / (32π)
  double incident_finite;  // W/m, ρ g H² c_g / 8
  double cwr_deep;
  double cwr_finite;
};
CaptureWidth capture_width_regular(double P, double D, double H, double T, const Water& water);
// Irregular: incident power ρ g Σ (a_i²/2) c_g(ω_i), deep water c_g = g / (2ω).
CaptureWidth capture_width_irregular(double P, double D,
                                     const std::vector<waves::WaveComponent>& components,
                                     const Water& water);

struct RegularOptions {
  double ramp_periods = 3;       // excitation ramp
  double transient_periods = 5;  // discarded after the ramp, at least; lengthened until the
                                 // free-oscillation transient (linear decay rate σ = (B + C r²) /
                                 // (2 (I + I_a))) has fallen by transient_decay
  double transient_decay = 1e-3;
  double max_transient_periods = 100;
  double periods = 30;  // averaged
  Tolerances tol{};     // max_step 0 -> T/10
  bool allow_breaking = false;
  bool record = false;
  int samples_per_period = 50;
  bool time_domain = false;  // integrate even where the frequency-domain level applies
};

// Whether a model level is answered in the frequency domain (rom/frequency_domain.hpp): the
// `linear` level alone, without quadratic damping, unless the time domain is asked for.
bool uses_frequency_domain(const Device& device, const Fidelity& fidelity, bool time_domain);

// A device in one regular wave: mean power for any C, counting evaluations.
class RegularPowerProblem {
 public:
  // Throws wec::input::InputError for a wave past breaking (unless allowed) or a wave
  // frequency outside the device's ω table.
  RegularPowerProblem(const Device& device, const Fidelity& fidelity, double H, double T,
                      const RegularOptions& options = {},
                      std::shared_ptr<const RadiationStateSpace> memory = nullptr);
  // Time-domain integration (whatever the level), with the device file's PTO spring or u's.
  PitchRecord run(double C) const;
  PitchRecord run(const Control& u) const;
  Schedule schedule(double C) const;  // the transient grows as C (the damping) falls
  // One evaluation at the problem's level: frequency domain where it applies, else run(u).
  ControlResponse evaluate(const Control& u) const;
  double power(double C) const { return evaluate({C, device_.pto.stiffness}).mean_power; }
  bool frequency_domain() const { return frequency_domain_; }
  CaptureWidth capture_width(double P) const;
  const LinearCoefficients& linear() const { return linear_; }
  const Device& device() const { return device_; }
  const RegularOptions& options() const { return options_; }
  double H() const { return H_; }
  double T() const { return T_; }
  long evaluations() const { return evaluations_; }
  const PitchModel& model() const { return *model_; }

 private:
  Device device_;
  double H_, T_;
  RegularOptions options_;
  LinearCoefficients linear_;
  std::unique_ptr<PitchModel> model_;
  Schedule schedule_;
  Tolerances tol_;
  bool frequency_domain_ = false;
  mutable long evaluations_ = 0;
};

struct IrregularOptions {
  double gamma = 3.3;           // JONSWAP peak enhancement; 1 = Pierson–Moskowitz
  unsigned seed = 1;            // random phases
  int components = 0;           // 0: enough that the sea does not repeat within the record
  double ramp_periods = 5;      // Tp
  double record_periods = 200;  // Tp averaged after the ramp
  Tolerances tol{};             // max_step 0 -> Tp/10
  bool allow_breaking = false;  // checked at (Hs, Tp) like a regular wave of height Hs
  bool record = false;
  int samples_per_period = 20;
  bool time_domain = false;  // integrate even where the frequency-domain level applies
};

// A device in an irregular sea (JONSWAP / Pierson–Moskowitz): mean power over the record.
class IrregularPowerProblem {
 public:
  IrregularPowerProblem(const Device& device, const Fidelity& fidelity, double Hs, double Tp,
                        const IrregularOptions& options = {},
                        std::shared_ptr<const RadiationStateSpace> memory = nullptr);
  // One Tp's sea at Hs = 1 m with what depends on it alone (the excitation harmonics, the
  // linear coefficients, the incident power), shared by a power matrix's Hs: a_i, the moment
  // harmonics and the excitation scale with Hs, the incident power with Hs². At a time-domain
  // `fidelity` the excitation is tabulated here, once per Tp (~0.1 s for 754 components), not
  // per sea state; at the frequency-domain level it is not (the harmonics are all it needs).
  struct UnitSea {
    std::vector<waves::WaveComponent> components;
    Excitation excitation;  // tabulated for the time-domain levels
    LinearCoefficients linear, representative;
    CaptureWidth incident;  // incident_deep, incident_finite at Hs = 1 m
  };
  static std::shared_ptr<const UnitSea> unit_sea(const Device& device, double Tp,
                                                 const IrregularOptions& options,
                                                 const Fidelity& fidelity);
  IrregularPowerProblem(const Device& device, const Fidelity& fidelity, double Hs, double Tp,
                        std::shared_ptr<const UnitSea> unit, const IrregularOptions& options,
                        std::shared_ptr<const RadiationStateSpace> memory = nullptr);
  // The sea the options ask for (JONSWAP, components and seed), not checked against breaking.
  static std::vector<waves::WaveComponent> sea_components(const Device& device, double Hs,
                                                          double Tp, const IrregularOptions& o);
  // Time-domain integration over the record (the model is built, and the excitation
  // tabulated, on the first call).
  PitchRecord run(double C) const;
  PitchRecord run(const Control& u) const;
  ControlResponse evaluate(const Control& u) const;  // frequency domain where it applies
  double power(double C) const { return evaluate({C, device_.pto.stiffness}).mean_power; }
  bool frequency_domain() const { return frequency_domain_; }
  CaptureWidth capture_width(double P) const;
  const LinearCoefficients& linear() const { return linear_; }  // at the peak frequency
  const std::vector<waves::WaveComponent>& components() const { return components_; }
  const Device& device() const { return device_; }
  const IrregularOptions& options() const { return options_; }
  double Hs() const { return Hs_; }
  double Tp() const { return Tp_; }
  long evaluations() const { return evaluations_; }
  const PitchModel& model() const;

 private:
  Device device_;
  Fidelity fidelity_;
  double Hs_, Tp_;
  std::vector<waves::WaveComponent> components_;
  LinearCoefficients linear_;
  IrregularOptions options_;
  std::shared_ptr<const UnitSea> unit_;
  LinearCoefficients representative_;  // at the excitation's representative ω (I_a, B)
  Excitation excitation_;              // the unit sea's, times Hs (its tables too)
  std::shared_ptr<const RadiationStateSpace> memory_;
  double tabulate_to_ = 0, tabulate_dt_ = 0;
  mutable std::unique_ptr<PitchModel> model_;
  Schedule schedule_;
  Tolerances tol_;
  bool frequency_domain_ = false;
  mutable long evaluations_ = 0;
};

// damping+stiffness at a time-domain level: the coarse grid (hundreds of integrations) is
// replaced by the frequency-domain optimum of the same wave at the `linear` level (B_q dropped;
// the same bounds and limits), refined locally (co.coarse_scan = false, co.start = that optimum).
// Nothing changes for damping alone or a frequency-domain problem.
void seed_from_frequency_domain(const RegularPowerProblem& p, ControlOptions& co);
void seed_from_frequency_domain(const IrregularPowerProblem& p, ControlOptions& co);

}  // namespace wec::rom
