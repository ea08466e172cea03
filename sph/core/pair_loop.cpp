#include "sph/core/pair_loop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sph/core/particles.hpp"
#include "sph/core/tait_eos.hpp"
#include "sph/core/wendland_c2.hpp"

namespace wec::sph {

std::string to_string(DensityDiffusion d) {
  switch (d) {
    case DensityDiffusion::none:
      return "none";
    case DensityDiffusion::molteni2009:
      return "molteni2009";
    case DensityDiffusion::fourtakas2019:
      return "fourtakas2019";
  }
  return "?";
}
std::string to_string(Viscosity v) {
  switch (v) {
    case Viscosity::none:
      return "none";
    case Viscosity::monaghan1992:
      return "monaghan1992";
    case Viscosity::lo_shao2002:
      return "lo_shao2002";
  }
  return "?";
}

namespace {

constexpr int kFluid = static_cast<int>(ParticleKind::fluid);
constexpr int kBody = static_cast<int>(ParticleKind::body);

// What one (i, j) evaluation knows; r = r_i - r_j, v = v_i - v_j, fac = (dW/dr)/r <= 0.
template <int Dim>
struct Pair {
  double r[Dim];
  double v[Dim];
  double r2, fac, vr, inv_r2_eta2;
  double rho_i, rho_j, inv_rho_j, c_i, c_j;
};

// ---- density diffusion policies (fluid-fluid pairs only) ----
struct NoDiffusion {
  static constexpr bool enabled = false;
  static constexpr bool drop_near_walls = false;
  NoDiffusion(const PairInput&, const PairModel&) {}
  template <int Dim>
  double term(const Pair<Dim>&) const {
    return 0.0;
  }
};

struct Molteni2009 {
  static constexpr bool enabled = true;
  // As DualSPHysics: the term is dropped for a fluid particle with a wall neighbour.
  static constexpr bool drop_near_walls = true;
  double coeff, mass;
  Molteni2009(const PairInput& in, const PairModel& m)
      : coeff(2.0 * m.delta * in.h * in.c0), mass(in.mass) {}
  // 2 delta h c0 (rho_j - rho_i) (r_ji . grad_i W)/(r^2 + eta^2) m_j/rho_j, r_ji.grad_i W = -r2 fac
  template <int Dim>
  double term(const Pair<Dim>& p) const {
    return coeff * (p.rho_j - p.rho_i) * (-p.r2 * p.fac) * p.inv_r2_eta2 * mass * p.inv_rho_j;
  }
};

struct Fourtakas2019 {
  static constexpr bool enabled = true;
  static constexpr bool drop_near_walls = false;  // the "full" variant skips wall neighbours only
  double coeff, mass, rho0;
  TaitRootMinusOne tait_root_minus_one;
  double k[3];  // -rho0 g / B: hydrostatic (p_j - p_i)/B = k . r_ij
  Fourtakas2019(const PairInput& in, const PairModel& m)
      : coeff(2.0 * m.delta * in.h * in.c0),
        mass(in.mass),
        rho0(in.rho0),
        tait_root_minus_one(in.eos_gamma) {
    for (int d = 0; d < 3; ++d) k[d] = -in.rho0 * in.gravity[d] / in.eos_b;
  }
  template <int Dim>
  double term(const Pair<Dim>& p) const {
    double kr = 0.0;
    for (int d = 0; d < Dim; ++d) kr += k[d] * p.r[d];
    // hydrostatic rho_j - rho_i from the inverse Tait EOS
    const double rho_h = rho0 * tait_root_minus_one(kr);
    return coeff * ((p.rho_j - p.rho_i) - rho_h) * (-p.r2 * p.fac) * p.inv_r2_eta2 * mass *
           p.inv_rho_j;
  }
};

// ---- viscosity policies: add to the scalar multiplying -m grad W, or to the acceleration ----
struct NoViscosity {
  NoViscosity(const PairInput&, const PairModel&) {}
  template <int Dim>
  void add(const Pair<Dim>&, double&, double*) const {}
};

struct Monaghan1992 {
  double alpha, h, mass;
  Monaghan1992(const PairInput& in, const PairModel& m) : alpha(m.alpha), h(in.h), mass(in.mass) {}
  template <int Dim>
  void add(const Pair<Dim>& p, double& scalar, double*) const {
    if (p.vr < 0.0) {
      const double mu = h * p.vr * p.inv_r2_eta2;
      scalar += -alpha * 0.5 * (p.c_i + p.c_j) * mu / (0.5 * (p.rho_i + p.rho_j));
    }
  }
};

struct LoShao2002 {
  double four_nu_m;
  LoShao2002(const PairInput& in, const PairModel& m) : four_nu_m(4.0 * m.nu * in.mass) {}
  template <int Dim>
  void add(const Pair<Dim>& p, double&, double* acc) const {
    const double s = four_nu_m * p.r2 * p.fac * p.inv_r2_eta2 / (p.rho_i + p.rho_j);
    for (int d = 0; d < Dim; ++d) acc[d] += s * p.v[d];
  }
};

template <int Dim, class Diffusion, class Visc>
void pair_loop(const NeighbourList& list, const PairInput& in, const PairModel& model,
               PairOutput& out) {
  const WendlandC2<Dim> kernel(in.h);
  const double support2 = kernel.support2();
  const double eta2 = 0.01 * in.h * in.h;
  const double m = in.mass;
  const Diffusion diffusion(in, model);
  const Visc viscosity(in, model);
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(in.n);
  const std::uint32_t* index = list.index.data();

#pragma omp parallel for schedule(static) if (n > 256)
  for (std::ptrdiff_t si = 0; si < n; ++si) {
    const std::size_t i = static_cast<std::size_t>(si);
    const int kind_i = in.kind[i];
    const bool fluid_i = kind_i == kFluid;
    const bool force_i = fluid_i || kind_i == kBody;
    const double* xi = in.position + i * Dim;
    const double* vi = in.velocity + i * Dim;
    const double rho_i = in.density[i], p_i = in.pressure[i], c_i = in.sound_speed[i];
    const double inv_rho_i = in.inv_density[i];
    double drho = 0.0, diff = 0.0, vmax = 0.0;
    double acc[Dim] = {};
    bool near_wall = false;

    // the list holds the particles within the support plus a skin, boundary-boundary pairs
    // excluded, in cell order (a fixed order: results do not depend on the thread count)
    for (std::size_t k = list.begin[i], k_end = list.begin[i + 1]; k < k_end; ++k) {
      const std::size_t j = index[k];
      Pair<Dim> p;
      const double* xj = in.position + j * Dim;
      p.r2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        p.r[d] = xi[d] - xj[d];
        p.r2 += p.r[d] * p.r[d];
      }
      if (p.r2 >= support2) continue;  // in the skin
      const bool fluid_j = in.kind[j] == kFluid;
      const double* vj = in.velocity + j * Dim;
      p.vr = 0.0;
      for (int d = 0; d < Dim; ++d) {
        p.v[d] = vi[d] - vj[d];
        p.vr += p.v[d] * p.r[d];
      }
      p.fac = kernel.grad_factor(std::sqrt(p.r2));
      p.inv_r2_eta2 = 1.0 / (p.r2 + eta2);
      p.rho_i = rho_i;
      p.rho_j = in.density[j];
      p.inv_rho_j = in.inv_density[j];
      // continuity: m_j v_ij . grad_i W_ij
      drho += m * p.vr * p.fac;
      vmax = std::max(vmax, std::abs(in.h * p.vr * p.inv_r2_eta2));
      if constexpr (Diffusion::enabled) {
        if (fluid_i) {
          if (fluid_j)
            diff += diffusion.term(p);
          else
            near_wall = true;
        }
      }
      if (force_i) {
        // momentum: -m_j ((p_i + p_j)/(rho_i rho_j) + Pi_ij) grad_i W_ij
        p.c_i = c_i;
        p.c_j = in.sound_speed[j];
        double scalar = (p_i + in.pressure[j]) * inv_rho_i * p.inv_rho_j;
        viscosity.add(p, scalar, acc);
        const double s = -m * scalar * p.fac;
        for (int d = 0; d < Dim; ++d) acc[d] += s * p.r[d];
      }
    }

    if constexpr (Diffusion::drop_near_walls) {
      if (near_wall) diff = 0.0;
    }
    out.density_rate[i] = drho + diff;
    out.viscous_rate[i] = vmax;
    for (int d = 0; d < Dim; ++d) out.acceleration[i * Dim + d] = force_i ? acc[d] : 0.0;
  }
}

template <int Dim, class Diffusion>
PairLoopFunction<Dim> select_viscosity(Viscosity v) {
  switch (v) {
    case Viscosity::none:
      return &pair_loop<Dim, Diffusion, NoViscosity>;
    case Viscosity::monaghan1992:
      return &pair_loop<Dim, Diffusion, Monaghan1992>;
    case Viscosity::lo_shao2002:
      return &pair_loop<Dim, Diffusion, LoShao2002>;
  }
  throw std::invalid_argument("select_pair_loop: unknown viscosity model");
}

}  // namespace

template <int Dim>
PairLoopFunction<Dim> select_pair_loop(const PairModel& model) {
  switch (model.diffusion) {
    case DensityDiffusion::none:
      return select_viscosity<Dim, NoDiffusion>(model.viscosity);
    case DensityDiffusion::molteni2009:
      return select_viscosity<Dim, Molteni2009>(model.viscosity);
    case DensityDiffusion::fourtakas2019:
      return select_viscosity<Dim, Fourtakas2019>(model.viscosity);
  }
  throw std::invalid_argument("select_pair_loop: unknown density diffusion model");
}

template PairLoopFunction<2> select_pair_loop<2>(const PairModel&);
template PairLoopFunction<3> select_pair_loop<3>(const PairModel&);

}  // namespace wec::sph
