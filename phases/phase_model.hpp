// How a phase comes in: a case lists its layers under `phases:`, each with a name and a model
// from this registry (one registration line in phases/register.cpp). The factory reads the
// phase's keys, makes its layer's fields and returns the phase; the builder places the
// particles of the phase's blocks once the walls have carved them.
#pragma once

#include <memory>
#include <string>

#include "constitutive/eos/equation_of_state.hpp"
#include "constitutive/soil/soil_model.hpp"
#include "core/config.hpp"
#include "core/phase.hpp"
#include "core/registry.hpp"

namespace geosph {

template <int D>
struct PhaseContext {
  World<D>& world;
  std::size_t layer;  // the layer made for the phase, named as the case names it
  const EosRegistry& equations_of_state;
  const SoilModelRegistry& soil_models;
};

template <int D>
using PhaseRegistry = Registry<std::unique_ptr<Phase<D>>, const Config&, PhaseContext<D>&>;

template <int D>
void register_phases(PhaseRegistry<D>& r);

}  // namespace geosph
