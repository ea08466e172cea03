#pragma once
// Observed order of convergence from three solutions at decreasing spacing (Celik et al. 2008,
// "Procedure for estimation and reporting of uncertainty due to discretization in CFD
// applications", fixed-point form for a non-constant refinement ratio).
namespace wec::calibration {

// f1 at the finest spacing h1 < h2 < h3. NaN when the differences change sign (oscillatory
// convergence) or vanish: no order can be observed then.
double observed_order(double h1, double h2, double h3, double f1, double f2, double f3);

}  // namespace wec::calibration
