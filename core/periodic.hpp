// Periodic axes of a domain: a particle that leaves through one face enters through the other,
// and pairs see each other across the seam (core/neighbours.hpp gives them the shortest x_ij).
#pragma once

#include <array>
#include <cmath>

#include "core/vec.hpp"

namespace geosph {

template <int D>
struct Periodicity {
  std::array<bool, D> axis{};  // periodic or not, by axis
  Vec<D> min = Vec<D>::Zero();
  Vec<D> length = Vec<D>::Zero();  // the period, on periodic axes

  bool any() const {
    for (int d = 0; d < D; ++d)
      if (axis[d]) return true;
    return false;
  }

  // x brought into [min, min + length) on every periodic axis.
  void wrap(Vec<D>& x) const {
    for (int d = 0; d < D; ++d) {
      if (!axis[d]) continue;
      const double s = x[d] - min[d];
      if (s >= 0.0 && s < length[d]) continue;
      double r = s - length[d] * std::floor(s / length[d]);
      if (r >= length[d]) r = 0.0;  // a rounding at the top face
      x[d] = min[d] + r;
    }
  }
};

}  // namespace geosph
