// Particles entering and leaving layers during a run (inflow, rain, outflow): what a component
// asks for between steps; the simulation removes, then places the new ones through the layer's
// phase (every field set as at the start) and lets the couplings finish them.
#pragma once

#include <cstddef>
#include <vector>

#include "core/vec.hpp"

namespace geosph {

// One particle placed from a block or a source: where, how fast, the height of the surface
// above it (its top, or the ground profile), and for a fluid the pressure it starts at on top of
// the hydrostatic one (Pa; an undrained load carried by the pore water).
template <int D>
struct PlacedParticle {
  Vec<D> x, v;
  double top;
  double pressure = 0.0;
};

template <int D>
class ParticleChanges {
 public:
  void reset(std::size_t layers) {
    additions_.assign(layers, {});
    removals_.assign(layers, {});
    any_ = false;
  }
  void add(std::size_t layer, const PlacedParticle<D>& p) {
    additions_.at(layer).push_back(p);
    any_ = true;
  }
  // By index into the layer as it is now (owned particles only).
  void remove(std::size_t layer, std::size_t index) {
    removals_.at(layer).push_back(index);
    any_ = true;
  }
  bool empty() const { return !any_; }
  const std::vector<PlacedParticle<D>>& additions(std::size_t layer) const {
    return additions_[layer];
  }
  const std::vector<std::size_t>& removals(std::size_t layer) const { return removals_[layer]; }

 private:
  std::vector<std::vector<PlacedParticle<D>>> additions_;
  std::vector<std::vector<std::size_t>> removals_;
  bool any_ = false;
};

}  // namespace geosph
