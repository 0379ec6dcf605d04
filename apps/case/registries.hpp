// Every registry of models a case can name, filled with the built-ins by register_builtins().
#pragma once

#include "boundaries/flow_boundary_model.hpp"
#include "boundaries/load_model.hpp"
#include "boundaries/wall_model.hpp"
#include "constitutive/eos/equation_of_state.hpp"
#include "constitutive/retention/retention_law.hpp"
#include "constitutive/soil/soil_model.hpp"
#include "core/kernel_registry.hpp"
#include "core/run/probes/probe.hpp"
#include "core/run/results.hpp"
#include "core/schemes/register.hpp"
#include "phases/couplings/coupling_model.hpp"
#include "phases/couplings/seepage_law.hpp"
#include "phases/phase_model.hpp"

namespace geosph {

template <int D>
struct Registries {
  KernelRegistry<D> kernels{"kernel"};
  TimeSchemeRegistry<D> time_schemes{"time scheme"};
  PhaseRegistry<D> phases{"phase model"};
  CouplingRegistry<D> couplings{"coupling model"};
  EosRegistry eos{"equation of state"};
  SoilModelRegistry soil_models{"soil model"};
  WallRegistry<D> walls{"wall model"};
  LoadRegistry<D> loads{"load model"};
  FlowBoundaryRegistry<D> boundaries{"boundary model"};
  SeepageLawRegistry seepage_laws{"seepage model"};
  RetentionLawRegistry retention_laws{"retention model"};
  ProbeRegistry<D> probes{"probe"};
  ResultRegistry results{"result"};
};

// The one place that lists every built-in family; a new family adds one line here.
template <int D>
void register_builtins(Registries<D>& r);

}  // namespace geosph
