// How a coupling comes in: a case lists them under `couplings:`, each with a model from this
// registry, the layers it joins (`between: [soil, water]`) and its law (one registration line
// in phases/couplings/register.cpp). The factory checks that the layers are of the phases it
// joins, configures them (a pore fluid, the buoyancy of the initial stress) and returns the
// component that computes the coupling's stages.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "constitutive/retention/retention_law.hpp"
#include "core/config.hpp"
#include "core/phase.hpp"
#include "core/registry.hpp"
#include "phases/couplings/seepage_law.hpp"

namespace geosph {

template <int D>
struct CouplingContext {
  World<D>& world;
  std::vector<Phase<D>*> between;  // the joined phases, in the case's order
  // Per wall of the case: the wall layer made for each layer it holds, by held layer's name.
  std::vector<std::map<std::string, std::size_t>> walls;
  const SeepageLawRegistry& seepage_laws;
  const RetentionLawRegistry& retention_laws;
  bool overlapping = false;  // set by the factory: the joined layers' blocks may overlap
};

template <int D>
using CouplingRegistry =
    Registry<std::unique_ptr<Component<D>>, const Config&, CouplingContext<D>&>;

template <int D>
void register_couplings(CouplingRegistry<D>& r);

}  // namespace geosph
