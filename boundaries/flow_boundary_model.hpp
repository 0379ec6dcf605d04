// How a flow boundary comes in: a case lists them under `boundaries:`, each a model from this
// registry acting on one fluid layer (a reservoir whose level is held, later outflow and drained
// faces), one registration line in boundaries/register.cpp. The factory returns the component;
// its totals (volumes let in and out) go to summary.json as `<name>_<total>`.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "core/config.hpp"
#include "core/registry.hpp"
#include "core/world.hpp"

namespace geosph {

template <int D>
class FlowBoundary : public Component<D> {
 public:
  virtual std::map<std::string, double> totals() const { return {}; }
};

template <int D>
struct FlowBoundaryContext {
  World<D>& world;
  std::size_t layer;  // the fluid layer it acts on
};

template <int D>
using FlowBoundaryRegistry =
    Registry<std::unique_ptr<FlowBoundary<D>>, const Config&, FlowBoundaryContext<D>&>;

template <int D>
void register_flow_boundaries(FlowBoundaryRegistry<D>& r);

}  // namespace geosph
