// Wall particles from geometry primitives, each with the normal of the side it faces (zero for
// the middle layer of a thin wall, which faces both sides).
#pragma once

#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/vec.hpp"

namespace geosph {

template <int D>
struct WallPoint {
  Vec<D> x;
  Vec<D> normal;
};

// `layers` rows of particles just outside the box faces; faces listed in `open` (by index
// 2*axis + (0 low, 1 high)) get none, e.g. an open top.
template <int D>
std::vector<WallPoint<D>> box_wall(const Vec<D>& lo, const Vec<D>& hi, double dx, int layers,
                                   const std::vector<int>& open) {
  std::vector<WallPoint<D>> out;
  int n[3] = {1, 1, 1}, start[3] = {0, 0, 0};
  for (int d = 0; d < D; ++d) {
    const int inside = static_cast<int>(std::lround((hi[d] - lo[d]) / dx));
    const bool open_lo = std::find(open.begin(), open.end(), 2 * d) != open.end();
    const bool open_hi = std::find(open.begin(), open.end(), 2 * d + 1) != open.end();
    start[d] = open_lo ? 0 : -layers;
    n[d] = inside + (open_hi ? 0 : layers) - start[d];
  }
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int idx[3] = {i + start[0], j + start[1], k + start[2]};
        Vec<D> p;
        for (int d = 0; d < D; ++d) p[d] = lo[d] + (idx[d] + 0.5) * dx;
        Vec<D> inner = p.cwiseMax(lo).cwiseMin(hi);
        const Vec<D> to_inside = inner - p;
        if (to_inside.norm() < 1e-12 * dx) continue;  // an interior point: fluid lives here
        out.push_back({p, to_inside.normalized()});
      }
  return out;
}

// A thin wall along a segment (2D), `layers` rows across it, centred on the line.
inline std::vector<WallPoint<2>> segment_wall(const Vec<2>& from, const Vec<2>& to, double dx,
                                              int layers) {
  std::vector<WallPoint<2>> out;
  const Vec<2> d = to - from;
  const double len = d.norm();
  if (len <= 0.0) throw std::invalid_argument("segment wall of zero length");
  const Vec<2> t = d / len;
  const Vec<2> nrm(-t[1], t[0]);
  const int along = std::max(1, static_cast<int>(std::lround(len / dx)));
  for (int a = 0; a < along; ++a)
    for (int l = 0; l < layers; ++l) {
      const double off = (l - 0.5 * (layers - 1)) * dx;
      const Vec<2> p = from + (a + 0.5) * (len / along) * t + off * nrm;
      const Vec<2> side =
          std::fabs(off) < 1e-12 ? Vec<2>::Zero() : Vec<2>((off > 0 ? 1.0 : -1.0) * nrm);
      out.push_back({p, side});
    }
  return out;
}

}  // namespace geosph
