#pragma once
// Harmonic coefficients of a sampled signal over whole periods: the building block of every
// frequency-domain fit (forced oscillation, excitation). Samples may be non-uniform; the integrals
// are trapezoidal over the samples inside the window, with the window ends linearly interpolated.
// On uniform samples over whole periods, trapezoidal quadrature is exact for every harmonic below
// the Nyquist limit, so the coefficients of a band-limited signal come back to round-off.
#include <complex>
#include <span>
#include <vector>

namespace wec::calibration {

// A time interval [begin, end] (s).
struct TimeWindow {
  double begin = 0.0;
  double end = 0.0;
  double length() const { return end - begin; }
};

// The longest window of whole periods of `period` inside [t_from, t_to] that ends at t_to
// (the end of a record is the most settled part). Throws if not even one period fits.
TimeWindow whole_periods(double period, double t_from, double t_to);

// One harmonic: y_n(t) = a cos(nωt) + b sin(nωt) = Re(phasor · e^{i nωt}), phasor = a − i b.
struct Harmonic {
  double cos_coefficient = 0.0;  // a
  double sin_coefficient = 0.0;  // b
  std::complex<double> phasor() const { return {cos_coefficient, -sin_coefficient}; }
  double amplitude() const;  // |phasor|
  double phase() const;      // arg(phasor): y_n = amplitude cos(nωt + phase)
};

// Mean of y over the window.
double window_mean(std::span<const double> t, std::span<const double> y, const TimeWindow& w);

// The n-th harmonic (n >= 1) of the fundamental angular frequency omega (rad/s) over the window,
// which should hold a whole number of fundamental periods. Throws CalibrationError on unsorted
// or mismatched samples, a window outside the record, or fewer than 4 samples per n-th period.
Harmonic project_harmonic(std::span<const double> t, std::span<const double> y, double omega, int n,
                          const TimeWindow& w);

// Harmonics 1..n_max.
std::vector<Harmonic> project_harmonics(std::span<const double> t, std::span<const double> y,
                                        double omega, int n_max, const TimeWindow& w);

// RMS over the window of y − (mean + Σ harmonics), divided by the RMS of y − mean: the share of
// the signal's fluctuation that the given harmonics do not explain (0 = exact, 1 = nothing).
double unexplained_fraction(std::span<const double> t, std::span<const double> y, double omega,
                            double mean, std::span<const Harmonic> harmonics, const TimeWindow& w);

}  // namespace wec::calibration
