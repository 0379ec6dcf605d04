// Dummy-particle wall (Adami et al. 2012 pressure extrapolation): each wall particle takes the
// Shepard-weighted pressure of the fluid on its side plus the hydrostatic head over the gap,
// the density the fluid's equation of state gives for it, and the mass of its fixed volume at
// that density (a fixed mass would shrink the wall's volume and let the fluid sink into it).
#pragma once

#include <algorithm>
#include <limits>
#include <vector>

#include "core/fluid_layer.hpp"
#include "core/pair_loop.hpp"
#include "core/world.hpp"

namespace geosph {

template <int D>
class DummyWall final : public Component<D> {
 public:
  DummyWall(std::string name, std::size_t wall_layer, const FluidLayer& fluid)
      : name_(std::move(name)), wall_(wall_layer), fluid_(fluid.layer()), eos_(fluid) {}

  std::string name() const override { return name_; }

  std::vector<Stage<D>> stages(const World<D>& w) override {
    const std::string wall = w.layers[wall_].name(), fluid = w.layers[fluid_].name();
    std::vector<std::string> at_fluid{"x", "p", "rho"};
    if (w.layers[fluid_].has_scalar(kPorosity)) at_fluid.push_back(kPorosity);
    Stage<D> st{"wall pressure from the fluid",
                wall,
                {},
                {},
                fields_of(wall, {"x", "normal"}),
                fields_of(wall, {"p", "rho", "m"}),
                [this](World<D>& world) { extrapolate(world); }};
    st.from(fluid, at_fluid);
    return {std::move(st)};
  }

 private:
  void extrapolate(World<D>& w) {
    auto& W = w.layers[wall_];
    const auto& F = w.layers[fluid_];
    if (!W.has_scalar("volume")) {
      W.add_scalar("volume");
      auto& vol = W.scalar("volume");
      for (std::size_t i = 0; i < W.size(); ++i) vol[i] = W.m[i] / W.rho[i];
    }
    // Pore water carries n rho_w: the head over the gap needs the intrinsic rho_w.
    const double* porosity = F.has_scalar(kPorosity) ? F.scalar(kPorosity).data() : nullptr;
    // Clamped at 0 against a free surface's tension, but for a pore water under suction, whose
    // walls must hold the suction too (at 0 they push it off the wall).
    const double least =
        F.has_scalar(kCapillaryPressure) ? -std::numeric_limits<double>::infinity() : 0.0;
    Extrapolate ex{W, W.vector("normal"), W.scalar("volume"), porosity, w.gravity, eos_, least};
    std::vector<Source<D>> src{{fluid_, &F}};
    run_interaction<D>(w.neighbours, wall_, W, src, w.kernel, ex);
  }

  struct Extrapolate {
    struct Acc {
      double w = 0.0, pw = 0.0;
      Vec<D> rho_x = Vec<D>::Zero();
    };
    ParticleSet<D>& wall;
    const std::vector<Vec<D>>& normal;
    const std::vector<double>& volume;
    const double* porosity;  // null: free water
    Vec<D> gravity;
    const FluidLayer& eos;
    double least_pressure;

    Acc initialize(std::size_t) const { return {}; }
    void interact(Acc& acc, std::size_t i, const Source<D>& s, std::uint32_t j,
                  const Pair<D>& pr) const {
      // A wall layer facing one side ignores the fluid behind it (thin walls, sheet piles).
      if (normal[i].dot(pr.xij) > 0.0) return;
      const auto& f = *s.set;
      acc.w += pr.w;
      acc.pw += f.p[j] * pr.w;
      const double rho_j = porosity ? f.rho[j] / porosity[j] : f.rho[j];
      acc.rho_x += rho_j * pr.w * pr.xij;  // x_wall - x_fluid
    }
    void update(std::size_t i, const Acc& acc) const {
      double p = 0.0;
      if (acc.w > 0.0) p = std::max(least_pressure, (acc.pw + gravity.dot(acc.rho_x)) / acc.w);
      wall.p[i] = p;
      wall.rho[i] = eos.density_for_pressure(p);
      wall.m[i] = wall.rho[i] * volume[i];
    }
  };

  std::string name_;
  std::size_t wall_, fluid_;
  const FluidLayer& eos_;
};

}  // namespace geosph
