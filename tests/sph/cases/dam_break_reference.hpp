#pragma once
// Martin & Moyce (1952) n^2 = 2 surge-front data (data/validation), and the comparison of an
// SPH front series with it.
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace wec::sph::scenetest {

struct FrontPoint {
  double T, Z;  // T = t sqrt(2 g / a), Z = front / a
};

// Every Martin & Moyce n^2 = 2 point in the file (all digitisations; not the Lobovsky column).
inline std::vector<FrontPoint> martin_moyce_n2_2() {
  std::ifstream in(std::string(WECSPH_SOURCE_DIR) +
                   "/data/validation/dambreak_martin_moyce_1952.csv");
  std::vector<FrontPoint> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("series", 0) == 0) continue;
    if (line.rfind("MM1952", 0) != 0) continue;
    std::stringstream ss(line);
    std::string name, t, z;
    std::getline(ss, name, ',');
    std::getline(ss, t, ',');
    std::getline(ss, z, ',');
    out.push_back({std::stod(t), std::stod(z)});
  }
  return out;
}

// Linear interpolation of a monotone time series.
inline double interpolate(const std::vector<double>& t, const std::vector<double>& y, double at) {
  for (std::size_t k = 1; k < t.size(); ++k)
    if (t[k] >= at) return y[k - 1] + (y[k] - y[k - 1]) * (at - t[k - 1]) / (t[k] - t[k - 1]);
  return y.back();
}

}  // namespace wec::sph::scenetest
