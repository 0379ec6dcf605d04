// Dummy-particle wall for a layer with a stress tensor (soil): each wall particle takes the
// Shepard-weighted stress of the soil on its side plus the overburden over the gap,
// sigma_w = (sum sigma_f W - (g . sum rho_f (x_w - x_f) W) I) / sum W, at rest (v = 0). A
// free-slip wall is the mirror image of the soil beside it: with M = I - 2 n n^T, its stress is
// M sigma_w M (the shear on the wall plane odd, so it passes none) and its velocity
// v_slip = M sum v_f W / sum W (the tangential motion carries on into the wall, the normal one
// turns over), so the wall rows continue the strain rate along the wall and pass none across it.
// A frictional wall is that mirror where the soil beside it slides, with the Coulomb traction
// tau = tan(phi_wall) sigma_n along the sliding put into its shear (a pair then passes the mean
// of the two, tau), and the no-slip wall where the soil beside it sticks: nearly at rest, with a
// shear within the limit. The traction comes from the wall's smooth Shepard stress; friction on
// each particle's own push swung with where the particle sat over the wall's lattice.
#pragma once

#include <algorithm>

#include "core/kernel.hpp"
#include "core/pair_loop.hpp"
#include "core/solid_layer.hpp"
#include "core/world.hpp"

namespace geosph {

template <int D>
class StressWall final : public Component<D> {
 public:
  StressWall(std::string name, std::size_t wall_layer, std::size_t soil_layer, WallContact contact)
      : name_(std::move(name)), wall_(wall_layer), soil_(soil_layer), contact_(contact) {}
  std::string name() const override { return name_; }

  std::vector<Stage<D>> stages(const World<D>& w) override {
    const std::string wall = w.layers[wall_].name(), soil = w.layers[soil_].name();
    const bool mirror = contact_.slip != WallContact::Slip::no_slip;
    Stage<D> st{"wall stress from the soil",
                wall,
                {},
                {},
                fields_of(wall, {"x", "normal"}),
                fields_of(wall, mirror ? std::vector<std::string>{"stress", kSlipVelocity}
                                       : std::vector<std::string>{"stress"}),
                [this](World<D>& world) { extrapolate(world); }};
    std::vector<std::string> reads{"x", "stress", "rho"};
    if (mirror) reads.push_back("v");
    if (w.layers[soil_].has_scalar(kCarriedWaterDensity)) reads.push_back(kCarriedWaterDensity);
    st.from(soil, reads);
    return {std::move(st)};
  }

 private:
  void extrapolate(World<D>& w) {
    auto& W = w.layers[wall_];
    const auto& S = w.layers[soil_];
    const bool mirror = contact_.slip != WallContact::Slip::no_slip;
    const bool frictional = contact_.slip == WallContact::Slip::frictional;
    Extrapolate ex{W.tensor("stress"),
                   W.vector("normal"),
                   S.tensor("stress"),
                   w.gravity,
                   mirror ? &W.vector(kSlipVelocity) : nullptr,
                   frictional ? contact_.friction_coefficient : -1.0,
                   w.dt / kernel_h(w.kernel),
                   S.has_scalar(kCarriedWaterDensity) ? &S.scalar(kCarriedWaterDensity) : nullptr,
                   flat(W)};
    run_interaction<D>(w.neighbours, wall_, W, {{soil_, &S}}, w.kernel, ex);
  }

  struct Extrapolate {
    struct Acc {
      double w = 0.0, rho = 0.0;
      Mat3 sw = Mat3::Zero();
      Vec<D> rho_x = Vec<D>::Zero(), v = Vec<D>::Zero();
    };
    std::vector<Mat3>& stress;
    const std::vector<Vec<D>>& normal;
    const std::vector<Mat3>& soil_stress;
    Vec<D> gravity;
    std::vector<Vec<D>>* slip_velocity;  // null unless the wall is a mirror
    double friction;                     // tan(phi_wall) of a frictional wall; < 0 otherwise
    double dt_over_h;                    // sets the speed below which the soil sticks
    const std::vector<double>* carried;  // the pore water the soil carries; null if none
    bool flat;                           // one normal for the whole wall (no corners)
    Acc initialize(std::size_t) const { return {}; }
    void interact(Acc& acc, std::size_t i, const Source<D>& s, std::uint32_t j,
                  const Pair<D>& pr) const {
      if (normal[i].dot(pr.xij) > 0.0) return;  // the soil behind a thin wall is not ours
      acc.w += pr.w;
      acc.sw += pr.w * soil_stress[j];
      if (friction >= 0.0) acc.rho += pr.w * s.set->rho[j];  // only friction needs it
      // The overburden over the gap weighs what the soil carries: its pore water too.
      const double rho_j = carried ? s.set->rho[j] + (*carried)[j] : s.set->rho[j];
      acc.rho_x += rho_j * pr.w * pr.xij;
      if (slip_velocity) acc.v += pr.w * s.set->v[j];
    }
    void update(std::size_t i, const Acc& acc) const {
      stress[i] = acc.w > 0.0 ? Mat3((acc.sw - gravity.dot(acc.rho_x) * Mat3::Identity()) / acc.w)
                              : Mat3::Zero();
      const Vec<D>& n = normal[i];
      if (!slip_velocity) {
        // Under soil that rests on a flat wall with gravity along it too (a slope's base), the
        // shear grows into the wall as the traction does, d(sigma n)/dn = -rho g: the wall
        // carries the soil's downslope weight (without it the row beside it slid off at once).
        // Not at a box's corners, whose normals lean: there the soil's stress varies along it.
        const Vec<D> g_t = gravity - gravity.dot(n) * n;
        if (flat && acc.w > 0.0 && gravity.dot(n) < 0.0 && !g_t.isZero(0.0)) {
          const double rho_dn = n.dot(acc.rho_x) / acc.w;  // rho (x_w - x_f) . n, the gap below
          Mat3 shear = Mat3::Zero();
          shear.template topLeftCorner<D, D>() =
              -rho_dn * (g_t * n.transpose() + n * g_t.transpose());
          stress[i] += shear;
        }
        return;
      }
      const Vec<D> v = acc.w > 0.0 ? Vec<D>(acc.v / acc.w) : Vec<D>::Zero();
      Vec<D> traction = Vec<D>::Zero();  // the friction's shear on the wall plane
      if (friction >= 0.0 && acc.w > 0.0) {
        // A pair passes the mean of the soil particle's stress and the wall's: the normal
        // compression between them is the soil's plus half the overburden to the wall particle.
        const Eigen::Matrix<double, D, D> sigma = stress[i].template topLeftCorner<D, D>();
        const Eigen::Matrix<double, D, D> soil = (acc.sw / acc.w).template topLeftCorner<D, D>();
        const Vec<D> t = sigma * n;
        const double compression = std::max(0.0, -0.5 * n.dot((sigma + soil) * n));
        const double limit = friction * compression;
        const Vec<D> shear = t - n.dot(t) * n, v_t = v - v.dot(n) * n;
        // Below the speed the limit traction would take from the soil beside the wall in one
        // step (over a kernel's depth), sliding would only turn it over: it sticks if it can.
        const double creep = limit * dt_over_h / (acc.rho / acc.w), speed = v_t.norm();
        if (speed <= creep && shear.norm() <= limit) {
          (*slip_velocity)[i] = Vec<D>::Zero();  // stuck: the no-slip wall
          return;
        }
        if (speed > 0.0)
          traction = v_t * (limit / speed);
        else if (shear.norm() > 0.0)
          traction = shear * (limit / shear.norm());
      }
      Mat3 mirror = Mat3::Identity();
      mirror.template topLeftCorner<D, D>() -= 2.0 * n * n.transpose();
      stress[i] = mirror * stress[i] * mirror;
      if (!traction.isZero(0.0)) {
        Mat3 add = Mat3::Zero();
        add.template topLeftCorner<D, D>() =
            2.0 * (traction * n.transpose() + n * traction.transpose());
        stress[i] += add;
      }
      (*slip_velocity)[i] = v - 2.0 * v.dot(n) * n;
    }
  };
  // Whether every particle of the wall has one normal: a flat wall (a block), not a box. Walls
  // do not move, so it is found once.
  bool flat(const ParticleSet<D>& W) {
    if (flat_ < 0) {
      const auto& n = W.vector("normal");
      flat_ = 1;
      for (std::size_t i = 1; i < W.size(); ++i)
        if ((n[i] - n[0]).squaredNorm() > 1e-20) flat_ = 0;
    }
    return flat_ == 1;
  }

  std::string name_;
  std::size_t wall_, soil_;
  WallContact contact_;
  int flat_ = -1;  // unknown yet
};

}  // namespace geosph
