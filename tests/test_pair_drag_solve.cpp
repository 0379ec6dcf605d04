// The momentum-conserving implicit drag (phases/couplings/pair_drag_solve.hpp) on the lattice of
// test_seepage_coupling: pore water moving through soil at rest, one velocity update with the
// drag alone (the other accelerations set to zero), against the frozen-partner update.
#include <gtest/gtest.h>

#include <cmath>

#include "apps/case/case_builder.hpp"
#include "phases/couplings/seepage.hpp"
#include "tests/seepage_lattice.hpp"

using namespace geosph;

namespace {

std::string case_text(const std::string& drag, double k) {
  return testing_support::seepage_lattice_case(
      "implicit_drag: " + drag +
          ", law: {model: darcy, hydraulic_conductivity: " + std::to_string(k) + "}",
      "[0.01, 0.002]");
}

struct Update {
  Vec<2> momentum_change = Vec<2>::Zero();  // sum m (v_new - v) over both layers
  double scale = 0.0;                       // sum |m (v_new - v)|
  std::vector<Vec<2>> water_v, soil_v;      // the new velocities
  int iterations = 0;
};

// One velocity update v = v + s a with a = 0 but for the drag.
Update drag_update(const std::string& drag, double k, double s) {
  auto cs = build_case<2>(Config::load_string(case_text(drag, k), "lattice.yaml"),
                          builtin_registries<2>());
  SeepageCoupling<2>* seepage = nullptr;
  for (auto& c : cs->sim.components)
    if (auto* p = dynamic_cast<SeepageCoupling<2>*>(c.get())) seepage = p;
  auto& w = cs->sim.world;
  cs->sim.initialize();
  const std::size_t water = w.layer_index("water"), soil = w.layer_index("soil");
  VelocityUpdate<2> up{s, std::vector<const std::vector<Vec<2>>*>(w.layers.size())};
  for (std::size_t l : {water, soil}) {
    auto& L = w.layers[l];
    for (auto& a : L.a) a.setZero();
    up.base[l] = &L.v;
  }
  seepage->implicit_velocity(w, up);
  Update u;
  u.iterations = seepage->drag_iterations();
  for (std::size_t l : {water, soil}) {
    const auto& L = w.layers[l];
    for (std::size_t i = 0; i < L.size(); ++i) {
      const Vec<2> dp = L.m[i] * s * L.a[i];
      u.momentum_change += dp;
      u.scale += dp.norm();
      (l == water ? u.water_v : u.soil_v).push_back(L.v[i] + s * L.a[i]);
    }
  }
  return u;
}

}  // namespace

// A stiff drag (k = 1e-6 m/s: s beta of about 100 at s = 1e-3 s): the frozen partners lose
// momentum (each layer relaxes toward the other's old velocity); the pair solve keeps it.
TEST(PairDragSolve, ConservesMomentumWhereTheFrozenPartnerDoesNot) {
  const auto frozen = drag_update("frozen_partner", 1e-6, 1e-3);
  const auto pairs = drag_update("momentum_conserving", 1e-6, 1e-3);
  ASSERT_GT(pairs.scale, 0.0);
  EXPECT_LT(pairs.momentum_change.norm(), 1e-10 * pairs.scale);
  EXPECT_GT(frozen.momentum_change.norm(), 1e-2 * frozen.scale);
  EXPECT_GT(pairs.iterations, 0);
  // The pair solve stops the relative flow at the mass-weighted mean velocity (n rho_w /
  // (n rho_w + (1 - n) rho_s) of the water's 0.01 m/s); the frozen partners all but swap them.
  const double water_share = 0.4 * 1000.0 / (0.4 * 1000.0 + 0.6 * 2650.0);
  double largest_soil = 0.0;
  for (const auto& v : pairs.soil_v) largest_soil = std::max(largest_soil, v[0]);
  EXPECT_NEAR(largest_soil, water_share * 0.01, 0.2 * water_share * 0.01);
}

// A soft drag (k = 1e-1 m/s: s beta about 1e-3): the two updates agree to second order in s beta.
TEST(PairDragSolve, AgreesWithTheFrozenPartnerWhereTheDragIsSoft) {
  const auto frozen = drag_update("frozen_partner", 1e-1, 1e-4);
  const auto pairs = drag_update("momentum_conserving", 1e-1, 1e-4);
  ASSERT_EQ(frozen.water_v.size(), pairs.water_v.size());
  double change = 0.0, difference = 0.0;
  for (std::size_t i = 0; i < frozen.water_v.size(); ++i) {
    change = std::max(change, (frozen.water_v[i] - Vec<2>(0.01, 0.002)).norm());
    difference = std::max(difference, (frozen.water_v[i] - pairs.water_v[i]).norm());
  }
  ASSERT_GT(change, 0.0);
  EXPECT_LT(difference, 0.01 * change);
  EXPECT_LT(pairs.momentum_change.norm(), 1e-10 * pairs.scale);
}
