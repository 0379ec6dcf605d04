// One term of a layer's energy record (core/energy.hpp): kinetic, potential drop, stored,
// dissipated, work done on it, or the balance's residual.
#pragma once

#include "core/energy.hpp"
#include "core/run/probes/probe.hpp"

namespace geosph {

template <int D>
class EnergyProbe final : public Probe<D> {
 public:
  EnergyProbe(std::string name, std::size_t layer, std::string term)
      : Probe<D>(std::move(name)), layer_(layer), term_(std::move(term)) {}
  double sample(const World<D>& w) const override {
    // The registry admits only a layer that keeps a record.
    return energy_term(w.energy[layer_], w.layers[layer_], w.gravity, term_);
  }

 private:
  std::size_t layer_;
  std::string term_;
};

}  // namespace geosph
