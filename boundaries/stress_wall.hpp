// Dummy-particle wall for a layer with a stress tensor (soil): each wall particle takes the
// Shepard-weighted stress of the soil on its side plus the overburden over the gap,
// sigma_w = (sum sigma_f W - (g . sum rho_f (x_w - x_f) W) I) / sum W, at rest (v = 0). A
// free-slip wall is the mirror image of the soil beside it: with M = I - 2 n n^T, its stress is
// M sigma_w M (the shear on the wall plane odd, so it passes none) and its velocity
// v_slip = M sum v_f W / sum W (the tangential motion carries on into the wall, the normal one
// turns over), so the wall rows continue the strain rate along the wall and pass none across it.
#pragma once

#include "core/pair_loop.hpp"
#include "core/solid_layer.hpp"
#include "core/world.hpp"

namespace geosph {

template <int D>
class StressWall final : public Component<D> {
 public:
  StressWall(std::string name, std::size_t wall_layer, std::size_t soil_layer, bool mirror = false)
      : name_(std::move(name)), wall_(wall_layer), soil_(soil_layer), slip_(mirror) {}
  std::string name() const override { return name_; }

  std::vector<Stage<D>> stages(const World<D>& w) override {
    const std::string wall = w.layers[wall_].name(), soil = w.layers[soil_].name();
    Stage<D> st{"wall stress from the soil",
                wall,
                {},
                {},
                fields_of(wall, {"x", "normal"}),
                fields_of(wall, slip_ ? std::vector<std::string>{"stress", kSlipVelocity}
                                      : std::vector<std::string>{"stress"}),
                [this](World<D>& world) { extrapolate(world); }};
    st.from(soil, slip_ ? std::vector<std::string>{"x", "stress", "rho", "v"}
                        : std::vector<std::string>{"x", "stress", "rho"});
    return {std::move(st)};
  }

 private:
  void extrapolate(World<D>& w) {
    auto& W = w.layers[wall_];
    const auto& S = w.layers[soil_];
    Extrapolate ex{W.tensor("stress"), W.vector("normal"), S.tensor("stress"), w.gravity,
                   slip_ ? &W.vector(kSlipVelocity) : nullptr};
    run_interaction<D>(w.neighbours, wall_, W, {{soil_, &S}}, w.kernel, ex);
  }

  struct Extrapolate {
    struct Acc {
      double w = 0.0;
      Mat3 sw = Mat3::Zero();
      Vec<D> rho_x = Vec<D>::Zero(), v = Vec<D>::Zero();
    };
    std::vector<Mat3>& stress;
    const std::vector<Vec<D>>& normal;
    const std::vector<Mat3>& soil_stress;
    Vec<D> gravity;
    std::vector<Vec<D>>* slip_velocity;  // null unless the wall is free-slip
    Acc initialize(std::size_t) const { return {}; }
    void interact(Acc& acc, std::size_t i, const Source<D>& s, std::uint32_t j,
                  const Pair<D>& pr) const {
      if (normal[i].dot(pr.xij) > 0.0) return;  // the soil behind a thin wall is not ours
      acc.w += pr.w;
      acc.sw += pr.w * soil_stress[j];
      acc.rho_x += s.set->rho[j] * pr.w * pr.xij;
      if (slip_velocity) acc.v += pr.w * s.set->v[j];
    }
    void update(std::size_t i, const Acc& acc) const {
      stress[i] = acc.w > 0.0 ? Mat3((acc.sw - gravity.dot(acc.rho_x) * Mat3::Identity()) / acc.w)
                              : Mat3::Zero();
      if (!slip_velocity) return;
      const Vec<D>& n = normal[i];
      Mat3 mirror = Mat3::Identity();
      mirror.template topLeftCorner<D, D>() -= 2.0 * n * n.transpose();
      stress[i] = mirror * stress[i] * mirror;
      const Vec<D> v = acc.w > 0.0 ? Vec<D>(acc.v / acc.w) : Vec<D>::Zero();
      (*slip_velocity)[i] = v - 2.0 * v.dot(n) * n;
    }
  };
  std::string name_;
  std::size_t wall_, soil_;
  bool slip_;
};

}  // namespace geosph
