// The share of a soil layer's moved interior particles that carry no stress (tension-cracked to
// the apex of the yield cone): moved, displaced more than a distance; interior, the kernel sum of
// every layer's particle volumes at the particle at least a fraction of a full support's.
#pragma once

#include "core/run/probes/probes.hpp"

namespace geosph {

template <int D>
class StressFreeFractionProbe final : public Probe<D> {
 public:
  StressFreeFractionProbe(std::string name, std::size_t layer, double moved, double interior,
                          double threshold)
      : Probe<D>(std::move(name)),
        layer_(layer),
        moved_(moved),
        interior_(interior),
        threshold_(threshold) {}

  double sample(const World<D>& w) const override {
    const auto& L = w.layers[layer_];
    const auto& sigma = L.tensor("stress");
    const auto& u = L.vector("displacement");
    std::size_t counted = 0, free = 0;
    for (std::size_t i = 0; i < L.owned(); ++i) {
      if (u[i].norm() <= moved_ || volume_sum(w, L.x[i]) < interior_) continue;
      ++counted;
      if (sigma[i].norm() <= threshold_) ++free;
    }
    return counted ? static_cast<double>(free) / static_cast<double>(counted) : 0.0;
  }

 private:
  static double volume_sum(const World<D>& w, const Vec<D>& at) {
    double sum = 0.0;
    for (std::size_t l = 0; l < w.layers.size(); ++l) sum += kernel_volume_sum(w, l, at);
    return sum;
  }

  std::size_t layer_;
  double moved_, interior_, threshold_;
};

}  // namespace geosph
