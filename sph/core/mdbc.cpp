#include "sph/core/mdbc.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "sph/core/particles.hpp"
#include "sph/core/wendland_c2.hpp"

namespace wec::sph {

namespace {
constexpr int kFluid = static_cast<int>(ParticleKind::fluid);
}  // namespace

template <int Dim>
void build_ghost_list(const CellList<Dim>& cells, const double* position, const int* kind,
                      const double* ghost, std::size_t n, double radius, NeighbourList& list) {
  const double r2max = radius * radius;
  list.radius = radius;
  const std::ptrdiff_t sn = static_cast<std::ptrdiff_t>(n);
  // two passes over the candidates (count, then fill): the list is rebuilt only when the
  // particle list is, so the second pass costs less than keeping per-thread buffers
  auto visit = [&](std::size_t i, auto&& take) {
    if (kind[i] == kFluid) return;
    const double* g = ghost + i * Dim;
    cells.for_each_candidate_run(cells.cell_of(g), [&](std::size_t b, std::size_t e) {
      for (std::size_t j = b; j < e; ++j) {
        if (kind[j] != kFluid) continue;
        double r2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
          const double dx = position[j * Dim + d] - g[d];
          r2 += dx * dx;
        }
        if (r2 < r2max) take(j);
      }
    });
  };
  list.begin.assign(n + 1, 0);
#pragma omp parallel for schedule(static) if (sn > 256)
  for (std::ptrdiff_t si = 0; si < sn; ++si) {
    std::size_t c = 0;
    visit(static_cast<std::size_t>(si), [&](std::size_t) { ++c; });
    list.begin[si + 1] = c;
  }
  for (std::size_t k = 1; k <= n; ++k) list.begin[k] += list.begin[k - 1];
  list.index.resize(list.begin[n]);
#pragma omp parallel for schedule(static) if (sn > 256)
  for (std::ptrdiff_t si = 0; si < sn; ++si) {
    std::size_t at = list.begin[si];
    visit(static_cast<std::size_t>(si),
          [&](std::size_t j) { list.index[at++] = static_cast<std::uint32_t>(j); });
  }
}

template <int Dim>
void mdbc_boundary_density(const NeighbourList& ghost_list, const MdbcInput& in, double* density) {
  using Matrix = Eigen::Matrix<double, Dim + 1, Dim + 1>;
  using Vector = Eigen::Matrix<double, Dim + 1, 1>;
  const WendlandC2<Dim> kernel(in.h);
  const double support2 = kernel.support2();
  const double m = in.mass;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(in.n);
#pragma omp parallel for schedule(static) if (n > 256)
  for (std::ptrdiff_t si = 0; si < n; ++si) {
    const std::size_t i = static_cast<std::size_t>(si);
    if (in.kind[i] == kFluid) continue;
    const double* g = in.ghost + i * Dim;
    // moments of the fluid around the ghost node: A [rho_g, grad rho_g] = b, from
    // rho_j ~ rho_g + (x_j - x_g).grad rho_g weighted by W and by grad W
    Matrix a = Matrix::Zero();
    Vector b = Vector::Zero();
    for (std::size_t k = ghost_list.begin[i]; k < ghost_list.begin[i + 1]; ++k) {
      const std::size_t j = ghost_list.index[k];
      double r[Dim];
      double r2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        r[d] = in.position[j * Dim + d] - g[d];
        r2 += r[d] * r[d];
      }
      if (r2 >= support2) continue;  // in the skin
      const double dist = std::sqrt(r2);
      const double w = kernel.value(dist);
      const double fac = kernel.grad_factor(dist);
      const double v = m / density[j];
      a(0, 0) += v * w;
      b(0) += m * w;
      for (int k1 = 0; k1 < Dim; ++k1) {
        const double grad = fac * r[k1];
        a(0, 1 + k1) += v * r[k1] * w;
        a(1 + k1, 0) += v * grad;
        b(1 + k1) += m * grad;
        for (int l = 0; l < Dim; ++l) a(1 + k1, 1 + l) += v * r[l] * grad;
      }
    }
    double rho = in.rho0;
    if (a(0, 0) > 0.0) {
      // det A is dimensionless: scaling the gradient rows by h and columns by 1/h cancels
      if (std::abs(a.determinant()) >= in.det_min) {
        const Vector s = a.partialPivLu().solve(b);
        rho = s(0);
        for (int d = 0; d < Dim; ++d) rho += (in.position[i * Dim + d] - g[d]) * s(1 + d);
      } else {
        rho = b(0) / a(0, 0);
      }
    }
    density[i] = std::max(rho, in.rho0);
  }
}

template void build_ghost_list<2>(const CellList<2>&, const double*, const int*, const double*,
                                  std::size_t, double, NeighbourList&);
template void build_ghost_list<3>(const CellList<3>&, const double*, const int*, const double*,
                                  std::size_t, double, NeighbourList&);
template void mdbc_boundary_density<2>(const NeighbourList&, const MdbcInput&, double*);
template void mdbc_boundary_density<3>(const NeighbourList&, const MdbcInput&, double*);

}  // namespace wec::sph
