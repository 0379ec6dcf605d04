// The renormalised density gradient of Antuono et al. (2010) for delta-SPH:
// <grad rho>_i = B_i^-1 sum_j (rho_j - rho_i) grad_i W_ij V_j with B_i = sum_j grad_i W_ij (x_j -
// x_i)^T V_j, exact for a linear density field, so that the diffusion it corrects carries no mass
// down a uniform pressure gradient (a seepage gradient in pore water, the hydrostatic one in free
// water). Pore water differences its intrinsic density rho / n over the mixture volumes m / rho.
#pragma once

#include <Eigen/LU>
#include <cmath>
#include <vector>

#include "core/pair_loop.hpp"
#include "core/particles.hpp"
#include "core/world.hpp"

namespace geosph {

inline const std::string kDensityGradient = "density_gradient";

template <int D>
using MatD = Eigen::Matrix<double, D, D>;

template <int D>
struct DensityGradientAcc {
  double density_i;  // the particle's own (intrinsic) density, once
  MatD<D> b = MatD<D>::Zero();
  Vec<D> sum = Vec<D>::Zero();
};

template <int D>
struct DensityGradientOf {
  const ParticleSet<D>* self;
  const double* porosity;  // pore water: the layer's porosity; else null
  std::vector<Vec<D>>* out;
  Vec<D> fallback;  // where B cannot be inverted: the hydrostatic gradient rho0 g / c0^2

  double density(std::size_t i) const {
    return porosity ? self->rho[i] / porosity[i] : self->rho[i];
  }
  DensityGradientAcc<D> initialize(std::size_t i) const { return {density(i)}; }
  void interact(DensityGradientAcc<D>& acc, std::size_t, const Source<D>&, std::uint32_t j,
                const Pair<D>& pr) const {
    const double vol_j = self->m[j] / self->rho[j];
    acc.b -= vol_j * pr.grad_w * pr.xij.transpose();
    acc.sum += vol_j * (density(j) - acc.density_i) * pr.grad_w;
  }
  // B is the identity in a full support, about diag(1, 1/2) at a flat free surface and has
  // det(B) about 0.1 at a block's corner (h = 1.3 dx); in a spray too thin to invert, the
  // hydrostatic gradient.
  void update(std::size_t i, const DensityGradientAcc<D>& acc) const {
    (*out)[i] = acc.b.determinant() > 0.01 ? Vec<D>(acc.b.inverse() * acc.sum) : fallback;
  }
};

template <int D>
void renormalised_density_gradient(const World<D>& w, std::size_t layer, const double* porosity,
                                   std::vector<Vec<D>>& out, const Vec<D>& fallback) {
  const auto& L = w.layers[layer];
  const DensityGradientOf<D> in{&L, porosity, &out, fallback};
  run_interaction<D>(w.neighbours, layer, L, {{layer, &L}}, w.kernel, in);
}

}  // namespace geosph
