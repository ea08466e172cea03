#pragma once
// Observed order of convergence from three solutions at decreasing spacing and the Richardson
// extrapolation it allows (Celik et al. 2008, "Procedure for estimation and reporting of
// uncertainty due to discretization in CFD applications", J. Fluids Eng. 130: fixed-point form
// for a non-constant refinement ratio, and the grid convergence index with safety factor 1.25).
namespace wec::calibration {

// f1 at the finest spacing h1 < h2 < h3. NaN when the differences change sign (oscillatory
// convergence) or vanish: no order can be observed then.
double observed_order(double h1, double h2, double h3, double f1, double f2, double f3);

// f extrapolated to h -> 0 from the finest two solutions at the observed order, and its
// uncertainty: the fine-grid GCI of Celik et al. as an absolute band, 1.25 |f_0 - f1|. Not valid
// (NaN members) where no order is observed.
struct Extrapolation {
  double order = 0.0, value = 0.0, uncertainty = 0.0;
  bool valid() const;
};
Extrapolation richardson(double h1, double h2, double h3, double f1, double f2, double f3);

// The limit h -> 0 the finest three support: the Richardson limit where they converge
// monotonically; else (oscillatory or flat convergence) the middle of their range with half the
// range as its band and no order (NaN), the bound Celik et al. give for oscillatory convergence.
Extrapolation limit_of(double h1, double h2, double h3, double f1, double f2, double f3);

}  // namespace wec::calibration
