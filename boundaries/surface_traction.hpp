// A traction on a face of a layer (a surcharge, a footing, the loading plate of an oedometer),
// passed whole: the face's area is shared among the layer's particles of the row at the face,
// and each takes the force t A_i, ramped linearly from zero over `ramp` seconds. A dummy-wall
// plate at -q passes only q / 2 to unloaded soil (the pair sum takes the mean of the two
// stresses); a force on the surface row passes all of it, because the symmetric stress sum
// leaves exactly the traction-free face's sigma . n A to be balanced (docs/VALIDATION.md).
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "core/world.hpp"

namespace geosph {

template <int D>
class SurfaceTraction final : public Component<D> {
 public:
  // area: the field of the layer that holds each loaded particle's share of the face (m^2 in
  // 3D, m in 2D; zero elsewhere).
  SurfaceTraction(std::string name, std::size_t layer, std::string area, const Vec<D>& traction,
                  double ramp)
      : name_(std::move(name)),
        layer_(layer),
        area_(std::move(area)),
        traction_(traction),
        ramp_(ramp) {}

  std::string name() const override { return name_; }

  // The fraction of the traction acting at time t.
  double factor(double t) const { return ramp_ > 0.0 ? std::min(1.0, t / ramp_) : 1.0; }

  std::vector<Stage<D>> stages(const World<D>& w) override {
    const std::string me = w.layers[layer_].name();
    return {{"load " + name_ + ": surface traction",
             me,
             {},
             {},
             fields_of(me, {"m", area_}),
             fields_of(me, {"a"}),
             [this](World<D>& world) { apply(world); }}};
  }

 private:
  void apply(World<D>& w) const {
    auto& L = w.layers[layer_];
    const auto& area = L.scalar(area_);
    const Vec<D> t = factor(w.t) * traction_;
    const long n = static_cast<long>(L.owned());
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
      if (area[i] > 0.0) L.a[i] += t * (area[i] / L.m[i]);
  }

  std::string name_;
  std::size_t layer_;
  std::string area_;
  Vec<D> traction_;
  double ramp_;
};

}  // namespace geosph
