// Regular particle lattices: cell-centred points of spacing dx (or one per axis) filling an
// axis-aligned box.
#pragma once

#include <cmath>
#include <vector>

#include "core/vec.hpp"

namespace geosph {

template <int D>
std::vector<Vec<D>> lattice_box(const Vec<D>& lo, const Vec<D>& hi, const Vec<D>& spacing) {
  std::vector<Vec<D>> out;
  int n[3] = {1, 1, 1};
  for (int d = 0; d < D; ++d)
    n[d] = std::max(0, static_cast<int>(std::lround((hi[d] - lo[d]) / spacing[d])));
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int idx[3] = {i, j, k};
        Vec<D> p;
        for (int d = 0; d < D; ++d) p[d] = lo[d] + (idx[d] + 0.5) * spacing[d];
        out.push_back(p);
      }
  return out;
}

template <int D>
std::vector<Vec<D>> lattice_box(const Vec<D>& lo, const Vec<D>& hi, double dx) {
  return lattice_box<D>(lo, hi, Vec<D>::Constant(dx));
}

}  // namespace geosph
