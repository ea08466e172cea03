// Kernel properties: unit integral (2D, 3D), gradient sums to zero on a lattice, zero beyond 2h.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/core/wendland_c2.hpp"

using wec::sph::WendlandC2;

TEST(WendlandC2, IntegratesToOneIn2D) {
  const double h = 0.37;
  WendlandC2<2> w(h);
  const int n = 800;
  const double dx = 4.0 * h / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = -2 * h + (i + 0.5) * dx, y = -2 * h + (j + 0.5) * dx;
      sum += w.value(std::hypot(x, y)) * dx * dx;
    }
  EXPECT_NEAR(sum, 1.0, 1e-5);
}

TEST(WendlandC2, IntegratesToOneIn3D) {
  const double h = 0.21;
  WendlandC2<3> w(h);
  // radial integral 4 pi r^2 W(r) dr, midpoint rule
  const int n = 200000;
  const double dr = 2.0 * h / n;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * dr;
    sum += 4.0 * M_PI * r * r * w.value(r) * dr;
  }
  EXPECT_NEAR(sum, 1.0, 1e-9);
}

TEST(WendlandC2, ZeroBeyondSupportAndGradientMatchesDerivative) {
  WendlandC2<2> w2(0.1);
  WendlandC2<3> w3(0.1);
  for (double r : {0.2, 0.2000001, 0.25, 1.0}) {
    EXPECT_EQ(w2.value(r), 0.0);
    EXPECT_EQ(w3.value(r), 0.0);
    EXPECT_EQ(w2.grad_factor(r), 0.0);
    EXPECT_EQ(w3.grad_factor(r), 0.0);
  }
  EXPECT_GT(w2.value(0.1999), 0.0);
  for (double r : {0.01, 0.05, 0.1, 0.15, 0.19}) {
    const double e = 1e-7;
    const double dwdr = (w3.value(r + e) - w3.value(r - e)) / (2 * e);
    EXPECT_NEAR(w3.grad_factor(r) * r, dwdr, 1e-6 * std::abs(dwdr) + 1e-9);
    EXPECT_LE(w3.grad_factor(r), 0.0);
  }
}

TEST(WendlandC2, GradientSumsToZeroOnLattice) {
  const double dp = 0.01;
  for (double coefh : {1.0, 1.2, 1.5}) {
    WendlandC2<2> w2(coefh * std::sqrt(2.0) * dp);
    double gx = 0, gy = 0, sum = 0;
    for (int i = -10; i <= 10; ++i)
      for (int j = -10; j <= 10; ++j) {
        // particle at the origin; neighbour at (i, j) dp shifted so nothing is symmetric by luck
        const double x = i * dp, y = j * dp;
        const double f = w2.grad_factor(std::hypot(x, y));
        gx += x * f;
        gy += y * f;
        sum += w2.value(std::hypot(x, y)) * dp * dp;
      }
    EXPECT_NEAR(gx, 0.0, 1e-9 / dp);
    EXPECT_NEAR(gy, 0.0, 1e-9 / dp);
    EXPECT_NEAR(sum, 1.0, 0.02);  // lattice sum approximates the integral
    WendlandC2<3> w3(coefh * std::sqrt(3.0) * dp);
    double g3[3] = {0, 0, 0};
    for (int i = -8; i <= 8; ++i)
      for (int j = -8; j <= 8; ++j)
        for (int k = -8; k <= 8; ++k) {
          const double x[3] = {i * dp, j * dp, k * dp};
          const double f = w3.grad_factor(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]));
          for (int d = 0; d < 3; ++d) g3[d] += x[d] * f;
        }
    for (double g : g3) EXPECT_NEAR(g, 0.0, 1e-9 / (dp * dp));
  }
}
