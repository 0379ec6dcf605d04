// The outflow boundary: water that runs into its zone leaves the run, none is left inside after a
// step, and the volume it reports is what the layer lost.
#include <gtest/gtest.h>

#include <string>

#include "apps/case/case_builder.hpp"

using namespace geosph;

TEST(Outflow, DrainsWhatEntersItsZoneAndCountsIt) {
  // A water block released against an open side: it runs out to the right into the drain.
  const std::string text = R"(name: drain
particles: {dx: 0.02}
gravity: [0, -9.81]
time: {end: 0.3, cfl: 0.2}
phases:
  - {name: water, model: water, eos: {model: tait, sound_speed: 20},
     blocks: [{min: [0, 0], max: [0.2, 0.3]}]}
walls:
  - {name: left, holds: [water], block: {min: [-0.06, 0], max: [0, 0.5], normal: [1, 0]}}
  - {name: base, holds: [water], block: {min: [-0.06, -0.06], max: [0.5, 0], normal: [0, 1]}}
boundaries:
  - {name: drain, model: outflow, layer: water, zone: {min: [0.3, -0.1], max: [0.6, 0.6]}}
)";
  auto cs = build_case<2>(Config::load_string(text, "drain.yaml"), builtin_registries<2>());
  cs->sim.initialize();
  const auto& L = cs->sim.world.layers[cs->sim.world.layer_index("water")];
  auto mass = [&] {
    double m = 0.0;
    for (std::size_t i = 0; i < L.size(); ++i) m += L.m[i];
    return m;
  };
  const double initial = mass();
  while (cs->sim.world.t < 0.3) {
    cs->sim.step();
    for (std::size_t i = 0; i < L.size(); ++i)
      ASSERT_LT(L.x[i][0], 0.3) << "step " << cs->sim.world.step;
  }
  double taken = -1.0;
  for (const auto& c : cs->counters)
    if (c.name == "drain_outflow_volume") taken = c.value();
  const double lost = initial - mass();
  EXPECT_GT(lost, 0.1 * initial);  // it did drain
  // Water leaving at the free surface is within 1 % of rho0.
  EXPECT_NEAR(taken * 1000.0, lost, 0.01 * lost);
}
