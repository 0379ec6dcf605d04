// The generic gather loop: each destination particle sums over its neighbours in each source
// layer. Interactions supply initialize(i) -> accumulator, interact(acc, i, source, j, pair) and
// update(i, acc); nothing is written to a neighbour, so no atomics and thread-count independence.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "core/kernel.hpp"
#include "core/neighbours.hpp"

namespace geosph {

template <int D>
struct Pair {
  Vec<D> xij;     // x_i - x_j
  double r;       // |x_ij|
  double w;       // W_ij
  Vec<D> grad_w;  // grad_i W_ij
};

// One source layer of an interaction; `tag` lets the interaction tell source kinds apart.
template <int D>
struct Source {
  std::size_t layer;
  const ParticleSet<D>* set;
  int tag = 0;
};

template <int D, class Kern, class Interaction>
void run_interaction_with(const NeighbourSearch<D>& ns, std::size_t dst_layer,
                          const ParticleSet<D>& dst, const std::vector<Source<D>>& sources,
                          const Kern& kernel, Interaction& in) {
  const long n = static_cast<long>(dst.owned());
  // Dynamic blocks: the work per particle is uneven (walls, free surfaces, the soil's tensile
  // pairs gather at the top), and a static half each left one thread waiting (soil 1.56x -> 1.88x).
#pragma omp parallel for schedule(dynamic, 1024)
  for (long ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    auto acc = in.initialize(i);
    const Vec<D> xi = dst.x[i];
    for (const Source<D>& s : sources) {
      const bool same = s.layer == dst_layer;
      ns.visit(xi, s.layer, s.set->x, [&](std::uint32_t j, const Vec<D>& xij, double r2) {
        if (same && j == i) return;
        const double r = std::sqrt(r2);
        const double fr = kernel.dw_over_r(r);
        Pair<D> pr{xij, r, kernel.w(r), xij * fr};
        in.interact(acc, i, s, j, pr);
      });
    }
    in.update(i, acc);
  }
}

// Picks the kernel type once, outside the loop.
template <int D, class Interaction>
void run_interaction(const NeighbourSearch<D>& ns, std::size_t dst_layer, const ParticleSet<D>& dst,
                     const std::vector<Source<D>>& sources, const Kernel<D>& kernel,
                     Interaction& in) {
  std::visit([&](const auto& k) { run_interaction_with<D>(ns, dst_layer, dst, sources, k, in); },
             kernel);
}

}  // namespace geosph
