// How a wall model comes in: its particles are made from the case geometry; the model decides
// how they act on the fluid (one registration line in boundaries/register.cpp).
#pragma once

#include "core/config.hpp"
#include "core/fluid_layer.hpp"
#include "core/registry.hpp"
#include "core/simulation.hpp"
#include "core/solid_layer.hpp"

namespace geosph {

template <int D>
struct WallContext {
  Simulation<D>& sim;
  std::size_t layer;
  FluidLayer* fluid;  // the fluid the wall holds (null when it holds soil or the case has none)
  SolidLayer* solid;  // the soil the wall holds (null when it holds water)
  double dx;
};

template <int D>
using WallRegistry = Registry<void, const Config&, WallContext<D>&>;

template <int D>
void register_walls(WallRegistry<D>& r);

}  // namespace geosph
