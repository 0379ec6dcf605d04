// The soil layer's energy record (core/energy.hpp) on a few particles: a block in free fall turns
// its potential energy into kinetic energy alone; an elastic block dropped onto a wall settles
// and a Drucker-Prager block slides down a slope into a heap, each closing its balance (kinetic
// + potential + elastic + dissipated - work done on it) within a small fraction of the potential
// energy it lost.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "apps/case/case_builder.hpp"

using namespace geosph;

namespace {

struct Terms {
  double t, kinetic, potential_drop, elastic, elastic_change, plastic, viscous, wall, stress_work,
      residual;
};

Terms terms_of(const World<2>& w) {
  const std::size_t l = w.layer_index("soil");
  const EnergyRecord& r = w.energy[l];
  auto t = [&](const char* term) { return energy_term(r, w.layers[l], w.gravity, term); };
  return {w.t,
          t("kinetic"),
          t("potential_drop"),
          t("elastic"),
          t("elastic") - r.elastic_start,
          t("plastic"),
          t("viscous"),
          t("wall"),
          t("stress_work"),
          t("residual")};
}

Terms run_to(const std::string& text, double t_end) {
  auto cs = build_case<2>(Config::load_string(text, "energy.yaml"), builtin_registries<2>());
  cs->sim.initialize();
  auto& w = cs->sim.world;
  while (w.t < t_end) cs->sim.step();
  const Terms e = terms_of(w);
  std::printf(
      "potential drop %.6g: kinetic %.6g elastic %.6g plastic %.6g viscous %.6g wall %.6g "
      "(stress work %.6g) residual %.3g\n",
      e.potential_drop, e.kinetic, e.elastic, e.plastic, e.viscous, e.wall, e.stress_work,
      e.residual);
  return e;
}

// A 0.1 m x 0.05 m block (dx = 0.01 m) of the given law from the height `base` up, under
// gravity tilted by tilt_deg, on a wall at y = 0 when one is given; no artificial stress.
std::string block(const std::string& law, double base, double tilt_deg, const std::string& wall,
                  double cfl = 0.3) {
  const double b = tilt_deg * std::numbers::pi / 180.0, g = 9.81;
  std::string text = "name: block\nparticles: {dx: 0.01}\ngravity: [" +
                     std::to_string(g * std::sin(b)) + ", " + std::to_string(-g * std::cos(b)) +
                     R"(]
time: {end: 1.0, cfl: )" +
                     std::to_string(cfl) +
                     R"(, scheme: symplectic}
phases:
  - {name: soil, model: soil, density: 2000, law: )" +
                     law + ", artificial_stress: {epsilon: 0}, blocks: [{min: [0, " +
                     std::to_string(base) + "], max: [0.1, " + std::to_string(base + 0.05) +
                     "]}]}\n";
  if (!wall.empty())
    text += "walls:\n  - {name: base, holds: [soil], slip: " + wall +
            ", block: {min: [-0.05, -0.02], max: [0.6, 0.0], normal: [0, 1]}}\n";
  return text;
}

const std::string kElastic = "{model: linear_elastic, young_modulus: 1.0e6, poisson_ratio: 0.3}";
const std::string kSand =
    "{model: drucker_prager, young_modulus: 1.0e6, poisson_ratio: 0.3, cohesion: 0, "
    "friction_angle: 20}";

}  // namespace

TEST(EnergyRecord, FreeFallTurnsPotentialIntoKineticEnergyOnly) {
  const Terms e = run_to(block(kElastic, 0.0, 0.0, ""), 0.1);
  EXPECT_NEAR(e.potential_drop, 0.5 * 10.0 * std::pow(9.81 * e.t, 2), 1e-6);  // m = 10 kg/m
  // The K0 start unloads as the block falls and rings a little (elastic, viscous).
  EXPECT_NEAR(e.kinetic, e.potential_drop, 1e-3 * e.potential_drop);
  EXPECT_LT(std::fabs(e.residual), 1e-4 * e.potential_drop);
  EXPECT_EQ(e.wall, 0.0);
  // An elastic law dissipates nothing: its plastic record is the time scheme's error in the
  // stored energy (the stress power is taken at the evaluation's stress), second order in dt.
  const Terms fine = run_to(block(kElastic, 0.0, 0.0, "", 0.15), 0.1);
  EXPECT_LT(std::fabs(e.plastic), 1e-4 * e.potential_drop);
  EXPECT_LT(std::fabs(fine.plastic), std::fabs(e.plastic) / 3.0);
}

// Dropped from 2 cm onto a no-slip wall: the block lands, bounces and rings; what it lost is
// kinetic, stored (elastic), dissipated (viscosity) or taken by the wall. (Started stress-free
// on the wall instead, it gains energy: the wall's work, the push of its overburden term on
// stress-free soil, issue 11.)
TEST(EnergyRecord, ElasticBlockDroppedOntoAWallClosesItsBalance) {
  const Terms e = run_to(block(kElastic, 0.02, 0.0, "no_slip"), 0.3);
  EXPECT_GT(e.potential_drop, 0.0);
  EXPECT_GT(e.elastic, 0.0);
  EXPECT_GT(e.viscous, 0.0);
  EXPECT_LT(std::fabs(e.residual), 0.02 * e.potential_drop);
  // Its plastic record is the time scheme's error (above), falling with dt.
  const Terms fine = run_to(block(kElastic, 0.02, 0.0, "no_slip", 0.15), 0.3);
  EXPECT_LT(std::fabs(e.plastic), 1e-3 * e.potential_drop);
  EXPECT_LT(std::fabs(fine.plastic), std::fabs(e.plastic) / 3.0);
}

// Sand (phi = 20 deg) under gravity tilted by 35 deg on a no-slip wall: the block fails and
// flows; the plastic work takes most of what it loses.
TEST(EnergyRecord, SandBlockFlowingDownASlopeClosesItsBalance) {
  const Terms e = run_to(block(kSand, 0.0, 35.0, "no_slip"), 0.3);
  EXPECT_GT(e.potential_drop, 0.0);
  EXPECT_GT(e.plastic, 0.0);
  EXPECT_GT(e.plastic, e.viscous);
  // The law's stress power (stored + plastic) is what the soil's stress forces took from the
  // motion: the discrete operators are duals up to the density differences of neighbours.
  EXPECT_NEAR(e.plastic + e.elastic_change, -e.stress_work, 0.03 * e.potential_drop);
  EXPECT_LT(std::fabs(e.residual), 0.03 * e.potential_drop);
}
