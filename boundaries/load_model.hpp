// How a load comes in: a case lists them under `loads:`, each a model from this registry acting
// on one layer's particles (one registration line in boundaries/register.cpp). The factory
// finds the particles it loads in the placed layer and returns the component that applies it.
#pragma once

#include <memory>

#include "core/config.hpp"
#include "core/registry.hpp"
#include "core/world.hpp"

namespace geosph {

template <int D>
using LoadRegistry = Registry<std::unique_ptr<Component<D>>, const Config&, World<D>&>;

template <int D>
void register_loads(LoadRegistry<D>& r);

}  // namespace geosph
