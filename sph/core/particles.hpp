#pragma once
// Particle fields, structure of arrays. Vectors are stored interleaved per particle
// (position[i*dim + d]) so that one particle's coordinates share a cache line; every other field
// is its own array. Fields an effect needs are allocated by that effect, not here.
#include <cstdint>
#include <vector>

namespace wec::sph {

// kind values as written to the output (`kind` dataset).
enum class ParticleKind : int {
  fluid = 0,
  wall = 1,  // boundary particle of a body that neither moves nor reports a load
  body = 2,  // boundary particle of a body that moves or reports its load
};

struct Particles {
  int dim = 2;
  std::vector<double> position;  // n*dim, m
  std::vector<double> velocity;  // n*dim, m/s
  std::vector<double> density;   // n, kg/m^3
  std::vector<int> kind;         // n, ParticleKind
  std::vector<std::int64_t> id;  // n, stable identity (creation order)
  std::vector<int> body;         // n, index of the owning body, -1 for fluid
  // n, resolution level (sph/core/resolution.hpp): spacing dp / 2^level, mass and smoothing
  // length to match; 0 everywhere in a scene without [[resolution.zones]]
  std::vector<int> level;
  // n, smoothing length (m): the level's, or graded towards the coarser level's near a zone's
  // edge (sph/core/resolution.hpp); 0 = the level's (the simulation fills it in)
  std::vector<double> smoothing_length;

  std::size_t size() const { return density.size(); }
  void resize(std::size_t n) {
    position.resize(n * dim);
    velocity.resize(n * dim);
    density.resize(n);
    kind.resize(n);
    id.resize(n);
    body.resize(n);
    level.resize(n);
    smoothing_length.resize(n);
  }
  void add(const double* x, const double* v, double rho, ParticleKind k, int body_index,
           int resolution_level = 0, double h = 0.0) {
    for (int d = 0; d < dim; ++d) {
      position.push_back(x[d]);
      velocity.push_back(v[d]);
    }
    density.push_back(rho);
    kind.push_back(static_cast<int>(k));
    id.push_back(static_cast<std::int64_t>(id.size()));
    body.push_back(body_index);
    level.push_back(resolution_level);
    smoothing_length.push_back(h);
  }
  bool is_fluid(std::size_t i) const { return kind[i] == static_cast<int>(ParticleKind::fluid); }
};

}  // namespace wec::sph
