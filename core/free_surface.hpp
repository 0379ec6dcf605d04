// Height of a layer's free surface above a horizontal position: where the kernel sum of the
// layer's volume c(z) = sum_j V_j W(x - x_j) on the vertical line falls to half its largest value
// there (the bulk's, or the bulk's as far as a wall cuts the kernel), searched down from above the
// highest particle near the line. A lattice's top row gives its cells' top, z + dx/2, at any
// position across the columns, and a stray drop or two does not reach half the bulk's sum.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "core/particles.hpp"

namespace geosph {

// Over the particles `among` (indices into L; null: every owned particle). NaN where none is
// within the kernel's support of the line.
template <int D, class Kern>
double free_surface_height(const ParticleSet<D>& L, const std::vector<std::size_t>* among,
                           const Kern& kernel, const Vec<D - 1>& a, double dx) {
  struct Near {
    double z, lateral2, volume;
  };
  const double support = kernel.support();
  std::vector<Near> near;
  double z_lo = std::numeric_limits<double>::infinity(), z_hi = -z_lo;
  auto consider = [&](std::size_t i) {
    double r2 = 0.0;
    for (int d = 0; d < D - 1; ++d) r2 += (L.x[i][d] - a[d]) * (L.x[i][d] - a[d]);
    if (r2 >= support * support) return;
    const double z = L.x[i][D - 1];
    near.push_back({z, r2, L.m[i] / L.rho[i]});
    z_lo = std::min(z_lo, z);
    z_hi = std::max(z_hi, z);
  };
  if (among)
    for (std::size_t i : *among) consider(i);
  else
    for (std::size_t i = 0; i < L.owned(); ++i) consider(i);
  if (near.empty()) return std::numeric_limits<double>::quiet_NaN();
  // Sorted by height, so that c(z) sums only the particles within the support of z.
  std::sort(near.begin(), near.end(), [](const Near& p, const Near& q) { return p.z < q.z; });
  auto c = [&](double z) {
    auto it = std::lower_bound(near.begin(), near.end(), z - support,
                               [](const Near& n, double v) { return n.z < v; });
    double s = 0.0;
    for (; it != near.end() && it->z <= z + support; ++it)
      s += it->volume * kernel.w(std::sqrt(it->lateral2 + (z - it->z) * (z - it->z)));
    return s;
  };
  const double dz = 0.25 * dx;
  double c_max = 0.0;
  for (double z = z_lo; z <= z_hi + dz; z += dz) c_max = std::max(c_max, c(z));
  const double half = 0.5 * c_max;
  // Down from above the kernel's reach to the first sample at half the bulk's sum, then bisect.
  double above = z_hi + support, below = above;
  while (below > z_lo - support && c(below) < half) {
    above = below;
    below -= dz;
  }
  for (int k = 0; k < 40 && above - below > 1e-6 * dx; ++k) {
    const double mid = 0.5 * (above + below);
    (c(mid) < half ? above : below) = mid;
  }
  return 0.5 * (above + below);
}

}  // namespace geosph
