#pragma once
// Seeded Gaussian noise for the synthetic calibration records (deterministic per seed).
#include <random>
#include <vector>

namespace wec::calibration::synthetic {

inline void add_noise(std::vector<double>& y, double sigma, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> n(0.0, sigma);
  for (double& v : y) v += n(gen);
}

}  // namespace wec::calibration::synthetic
