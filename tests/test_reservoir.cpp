// The reservoir boundary: it holds a tank's level within dx/2 of a target that rises and falls
// along a table (the level read by the surface_height probe, independently of its own count),
// accounts for the water it lets in and out, and refuses zones and levels it cannot hold.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "apps/case/case_builder.hpp"
#include "boundaries/reservoir.hpp"
#include "tests/case_runner.hpp"

using namespace geosph;
using testing_support::build_from_text;

namespace {
std::string tank(const std::string& reservoir) {
  return R"(name: tank
particles: {dx: 0.02}
gravity: [0, -9.81]
time: {end: 1.0, cfl: 0.2}
phases:
  - {name: water, model: water, eos: {model: tait, sound_speed: 20},
     blocks: [{min: [0, 0], max: [0.2, 0.3]}]}
walls:
  - {name: left, holds: [water], block: {min: [-0.06, 0], max: [0, 0.7], normal: [1, 0]}}
  - {name: right, holds: [water], block: {min: [0.2, 0], max: [0.26, 0.7], normal: [-1, 0]}}
  - {name: base, holds: [water], block: {min: [-0.06, -0.06], max: [0.26, 0], normal: [0, 1]}}
boundaries:
  - )" + reservoir +
         R"(
probes:
  - {name: level, model: surface_height, layer: water, at: [0.1], band: 0.1}
)";
}

// The case's reservoir named tank_level.
Reservoir<2>* tank_reservoir(Case<2>& cs) {
  for (auto& c : cs.sim.components)
    if (c->name() == "tank_level") return dynamic_cast<Reservoir<2>*>(c.get());
  return nullptr;
}

double total(const Case<2>& cs, const std::string& name) {
  for (const auto& c : cs.counters)
    if (c.name == name) return c.value();
  ADD_FAILURE() << "no counter " << name;
  return NAN;
}
}  // namespace

TEST(Reservoir, HoldsALevelAlongATable) {
  // Still, then up 0.1 m in 0.4 s, then down 0.06 m in 0.4 s, then still.
  auto cs = build_from_text(
      tank("{name: tank_level, model: reservoir, layer: water, zone: {min: [0, 0.02], max: [0.2, "
           "0.7]}, level: [[0, 0.3], [0.1, 0.3], [0.5, 0.4], [0.9, 0.34]]}"),
      "tank.yaml");
  const Reservoir<2>* res = tank_reservoir(*cs);
  ASSERT_NE(res, nullptr);
  const auto& probe = *cs->probes.at(0);
  const double dx = 0.02;
  double worst = 0.0;
  while (cs->sim.world.t < 1.0) {
    cs->sim.step();
    const double t = cs->sim.world.t;
    // The target moves 0.25 m/s at most: the level follows within a step or two of it.
    const double lag = std::abs(res->target(t) - res->target(std::max(0.0, t - 0.01)));
    worst = std::max(worst, std::abs(probe.sample(cs->sim.world) - res->target(t)) - lag);
  }
  EXPECT_LT(worst, 0.5 * dx);
  const double level = probe.sample(cs->sim.world);
  EXPECT_NEAR(level, 0.34, 0.1 * dx);
  // What came in less what went out is the water the tank gained (0.04 m over 0.2 m).
  const double gained =
      total(*cs, "tank_level_inflow_volume") - total(*cs, "tank_level_outflow_volume");
  EXPECT_NEAR(gained, 0.04 * 0.2, 2.0 * dx * dx);
  EXPECT_GT(total(*cs, "tank_level_outflow_volume"), 0.05 * 0.2);  // it did take water off
}

TEST(Reservoir, RefusesWhatItCannotHold) {
  auto fails = [](const std::string& reservoir, const std::string& says) {
    try {
      build_from_text(tank(reservoir), "tank.yaml");
      ADD_FAILURE() << "accepted " << reservoir;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  fails(
      "{name: r, model: reservoir, layer: water, zone: {min: [0, 0.02], max: [0.19, 0.7]}, "
      "level: 0.3}",
      "whole number of spacings");
  fails(
      "{name: r, model: reservoir, layer: water, zone: {min: [0, 0.02], max: [0.2, 0.7]}, "
      "level: 0.69}",
      "at least dx below its top");
  fails(
      "{name: r, model: reservoir, layer: water, zone: {min: [0, 0.02], max: [0.2, 0.7]}, "
      "level: [[0, 0.3], [0, 0.4]]}",
      "times must increase");
  fails("{name: r, model: reservoir, layer: water, zone: {min: [0, 0.02], max: [0.2, 0.7]}}",
        "level");
  fails(
      "{name: r, model: reservoir, layer: sand, zone: {min: [0, 0.02], max: [0.2, 0.7]}, "
      "level: 0.3}",
      "sand");
  fails(
      "{name: r, model: reservoir, layer: water, zone: {min: [0, 0.02], max: [0.2, 0.7]}, "
      "level: 0.3, tolerance: 0.02}",
      "tolerance");
}

// A column of the zone that water has drifted out of, over its edge (against a wall, say): the
// water it adds there goes on top of the water beside it, not at the zone's bottom inside it.
TEST(Reservoir, AddsAboveTheWaterBesideAnEmptiedColumn) {
  auto cs = build_from_text(
      tank("{name: tank_level, model: reservoir, layer: water, zone: {min: [0.011, 0.02], max: "
           "[0.191, 0.7]}, level: 0.36}"),
      "tank.yaml");
  auto& w = cs->sim.world;
  auto& L = w.layers[w.layer_index("water")];
  // The zone's first column spans x 0.011-0.031: move its particles (x = 0.03) just past it.
  for (std::size_t i = 0; i < L.owned(); ++i)
    if (std::fabs(L.x[i][0] - 0.03) < 1e-9) L.x[i][0] = 0.0312;
  Reservoir<2>* res = tank_reservoir(*cs);
  ASSERT_NE(res, nullptr);
  ParticleChanges<2> ch;
  ch.reset(w.layers.size());
  res->exchange(w, ch);
  const auto& added = ch.additions(w.layer_index("water"));
  ASSERT_EQ(added.size(), 9u);  // 0.06 m short over 9 columns: one each
  for (const auto& p : added) EXPECT_GT(p.x[1], 0.3) << "at x = " << p.x[0];
}

// With a tolerance the reservoir leaves a level alone while it reads within it (the level
// probe's own noise made the half-particle band add and take off water every few steps), and
// once it strays further brings it back within half a particle. One particle on this 0.2 m
// tank raises the level by dx^2 / 0.2 = 2 mm: the target 1.4 mm above the water is more than
// half a particle short, within a 5 mm tolerance; 10 mm above is beyond it.
TEST(Reservoir, ToleranceLeavesTheLevelAloneWithinIt) {
  auto added = [](double level, const std::string& tolerance) {
    auto cs = build_from_text(
        tank("{name: tank_level, model: reservoir, layer: water, zone: {min: [0, 0.02], max: "
             "[0.2, 0.7]}, level: " +
             std::to_string(level) + tolerance + "}"),
        "tank.yaml");
    auto& w = cs->sim.world;
    Reservoir<2>* res = tank_reservoir(*cs);
    EXPECT_NE(res, nullptr);
    ParticleChanges<2> ch;
    ch.reset(w.layers.size());
    res->exchange(w, ch);
    return ch.additions(w.layer_index("water")).size();
  };
  EXPECT_EQ(added(0.3014, ""), 1u);
  EXPECT_EQ(added(0.3014, ", tolerance: 0.005"), 0u);
  EXPECT_EQ(added(0.31, ", tolerance: 0.005"), 5u);
}
