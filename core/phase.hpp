// A layer's physics as the case builder sees it, without knowing which phase it is: the layer it
// owns, the density its wall particles carry, and its initial state on the particles placed
// from the case's blocks (hydrostatic density, geostatic stress, ...).
#pragma once

#include <vector>

#include "core/fluid_layer.hpp"
#include "core/solid_layer.hpp"
#include "core/world.hpp"

namespace geosph {

template <int D>
class Phase : public Component<D> {
 public:
  virtual std::size_t layer() const = 0;
  // Density of the wall particles that hold this layer.
  virtual double wall_density() const = 0;
  // Appends the placed particles to the layer, each with its initial state (at the start and
  // for particles that enter during a run).
  virtual void place(World<D>& w, const std::vector<PlacedParticle<D>>& particles) = 0;
  // What walls may know of the layer: a fluid (pressure) or a solid (stress); null otherwise.
  virtual FluidLayer* fluid() { return nullptr; }
  virtual SolidLayer* solid() { return nullptr; }
};

}  // namespace geosph
