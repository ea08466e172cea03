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

// The lowest observed order from which limit_of extrapolates. Below it the three solutions
// converge monotonically but are not yet in the asymptotic range (the differences shrink too
// slowly), and the Richardson step overshoots: laminar forced damping at dp 0.2 / 0.17 / 0.14 m
// falls 3616 / 3017 / 2373 N·m·s/rad, order 0.59, "limit" −2928 (docs/ACCURACY_3D_LAMINAR.md).
// The SPH interpolation is first order at least, so an order under 1 is not the method's.
constexpr double kMinExtrapolationOrder = 1.0;

// The limit h -> 0 the finest three support: the Richardson limit where they converge
// monotonically at an observed order of at least kMinExtrapolationOrder; for oscillatory or flat
// convergence the middle of their range with half the range as its band and no order (NaN), the
// bound Celik et al. give for oscillatory convergence; none (NaN value, `order` the observed
// one) where they converge monotonically at a lower order.
Extrapolation limit_of(double h1, double h2, double h3, double f1, double f2, double f3);

// Where the finest run (f1 at h1) is not within `tol` of a Richardson limit e: the spacing at
// which the error law of the observed order, |f − f0| = |f1 − f0| (h / h1)^order, reaches
// tol |f0|. NaN without an observed order or with f1 already within it.
double spacing_for_tolerance(double h1, double f1, const Extrapolation& e, double tol);

// The cost of a run at spacing h from two runs' costs (c1 at h1 < h2's c2), scaled as they
// scale: c1 (h1 / h)^exponent, exponent = ln(c1 / c2) / ln(h2 / h1) (3D SPH: 4 ideally, particles
// times steps). NaN members where the costs are unknown or do not grow as h falls.
struct CostScaling {
  double value = 0.0, exponent = 0.0;
};
CostScaling cost_at_spacing(double h1, double c1, double h2, double c2, double h);

}  // namespace wec::calibration
