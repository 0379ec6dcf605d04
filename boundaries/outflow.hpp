// An outflow zone: water that enters it leaves the run (a drain, the end of a flume), between
// steps. The volume taken out, each particle's water volume (m / rho times its porosity where
// the layer carries one: m over its intrinsic density), is reported.
#pragma once

#include <map>
#include <string>

#include "boundaries/flow_boundary_model.hpp"
#include "core/particles.hpp"

namespace geosph {

template <int D>
class Outflow final : public FlowBoundary<D> {
 public:
  Outflow(std::string name, std::size_t layer, Vec<D> lo, Vec<D> hi)
      : name_(std::move(name)), layer_(layer), lo_(lo), hi_(hi) {}

  std::string name() const override { return name_; }

  void exchange(const World<D>& w, ParticleChanges<D>& ch) override {
    const auto& L = w.layers[layer_];
    const double* n = L.has_scalar(kPorosity) ? L.scalar(kPorosity).data() : nullptr;
    for (std::size_t i = 0; i < L.owned(); ++i) {
      if (!inside_box<D>(L.x[i], lo_, hi_)) continue;
      ch.remove(layer_, i);
      taken_ += L.m[i] / L.rho[i] * (n ? n[i] : 1.0);
    }
  }

  std::map<std::string, double> totals() const override { return {{"outflow_volume", taken_}}; }
  void save_state(StateMap& s) const override { s["outflow." + name_] = {taken_}; }
  void load_state(const StateMap& s) override {
    const auto it = s.find("outflow." + name_);
    if (it != s.end() && it->second.size() == 1) taken_ = it->second[0];
  }

 private:
  std::string name_;
  std::size_t layer_;
  Vec<D> lo_, hi_;
  double taken_ = 0.0;
};

}  // namespace geosph
