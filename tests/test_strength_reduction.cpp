// The strength-reduction driver's pieces: reduced strength, the failure criterion, its keys.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "apps/case/strength_reduction.hpp"
#include "constitutive/soil/drucker_prager.hpp"
#include "tests/case_runner.hpp"
#include "tests/output_files.hpp"

using namespace geosph;

TEST(StrengthReduction, TheLawGivesItsReducedCopy) {
  const DruckerPrager law(1e8, 0.3, 10e3, 20.0, 5.0,
                          DruckerPrager::Matching::mohr_coulomb_plane_strain);
  const auto reduced = law.strength_reduced(1.4);
  ASSERT_NE(reduced, nullptr);
  const auto s = reduced->strength();
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].first, "cohesion");
  EXPECT_NEAR(s[0].second, 10e3 / 1.4, 1e-9);
  const double rad = std::numbers::pi / 180.0;
  EXPECT_EQ(s[1].first, "friction_angle");
  EXPECT_NEAR(std::tan(s[1].second * rad), std::tan(20.0 * rad) / 1.4, 1e-12);
  // The same stiffness; at SRF 1 the same law.
  EXPECT_EQ(reduced->shear_modulus(), law.shear_modulus());
  const auto same = law.strength_reduced(1.0);
  const auto* dp = dynamic_cast<const DruckerPrager*>(same.get());
  ASSERT_NE(dp, nullptr);
  EXPECT_NEAR(dp->k_c(), law.k_c(), 1e-9 * law.k_c());
  EXPECT_NEAR(dp->alpha_phi(), law.alpha_phi(), 1e-15);
  // A purely elastic law has no strength to reduce.
  EXPECT_EQ(LinearElastic(1e8, 0.3).strength_reduced(1.2), nullptr);
}

TEST(StrengthReduction, GrowthOverTheWindowDecides) {
  StrengthReductionSpec spec;
  spec.growth_limit = 0.01;
  spec.window = 0.25;
  std::vector<double> t, settles, creeps;
  for (int k = 0; k <= 100; ++k) {
    t.push_back(0.06 * k);
    settles.push_back(0.02 * (1.0 - std::exp(-t.back())));  // comes to rest at 2 cm
    creeps.push_back(0.01 * t.back());                      // 1 cm/s, without end
  }
  EXPECT_FALSE(displacement_unbounded(t, settles, spec));
  EXPECT_TRUE(displacement_unbounded(t, creeps, spec));
  spec.displacement_limit = 0.015;
  EXPECT_TRUE(displacement_unbounded(t, settles, spec));
}

TEST(StrengthReduction, KeysAreChecked) {
  const std::string base =
      "name: s\nphases:\n  - name: soil\n    model: soil\n    law: {model: drucker_prager, "
      "young_modulus: 1e8, cohesion: 1e4, "
      "friction_angle: 20}\n"
      "probes:\n  - {name: crest, model: displacement, layer: soil}\n  - {name: top, model: "
      "surface_height, "
      "layer: soil, at: [0]}\n";
  auto error = [&](const std::string& sr) {
    try {
      read_strength_reduction(Config::load_string(base + sr, "sr.yaml"));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const auto ok = read_strength_reduction(Config::load_string(
      base + "strength_reduction: {factors: {from: 1.0, to: 1.5}, probe: crest}\n", "sr.yaml"));
  ASSERT_EQ(ok.factors.size(), 11u);
  EXPECT_NEAR(ok.factors.back(), 1.5, 1e-12);
  std::string e = error("strength_reduction: {factors: {from: 1.0, to: 1.5}, probe: top}\n");
  EXPECT_NE(e.find("sr.yaml:9:"), std::string::npos) << e;
  EXPECT_NE(e.find("displacement probe"), std::string::npos) << e;
  e = error("strength_reduction: {factors: {from: 1.5, to: 1.0}, probe: crest}\n");
  EXPECT_NE(e.find("to must not be below from"), std::string::npos) << e;
  e = error("strength_reduction: {factors: {from: 1.0, to: 1.5}, probe: crest, growth: 1}\n");
  EXPECT_NE(e.find("growth"), std::string::npos) << e;
  EXPECT_EQ(ok.layer, "soil");
  e = error("strength_reduction: {factors: {from: 1.0, to: 1.5}, probe: crest, layer: rock}\n");
  EXPECT_NE(e.find("no soil layer named 'rock'"), std::string::npos) << e;
}

// The sweep itself on the dry slope, coarse and short (its factor of safety is checked in
// tests/test_soil_cases.cpp): the factors in order, each run in a folder of its own and a row of
// strength_reduction.csv, stopping at the first that fails (SRF 1 moves 0.07 mm over the last
// quarter, SRF 2 0.12 m), whose results are kept.
TEST(StrengthReduction, SweepStopsAtTheFirstFactorThatFails) {
  const auto r = testing_support::run_shipped_case(
      "slope_dry/slope_dry.yaml",
      {"particles.dx=1.0", "time.end=1.5", "strength_reduction.factors.from=1.0",
       "strength_reduction.factors.to=3.0", "strength_reduction.factors.step=1.0"},
      "strength_reduction_sweep");
  const std::filesystem::path out = r.out_dir;
  const std::vector<std::string> rows =
      testing_support::lines_of(testing_support::read_text(out / "strength_reduction.csv"));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], "srf,cohesion,friction_angle,displacement,growth,failed");
  EXPECT_EQ(rows[1].substr(0, 14), "1.00,10000,20,");
  EXPECT_EQ(rows[1].back(), '0');
  EXPECT_EQ(rows[2].substr(0, 10), "2.00,5000,");
  EXPECT_EQ(rows[2].back(), '1');
  EXPECT_DOUBLE_EQ(r.results.at("factor_of_safety"), 2.0);
  EXPECT_GT(r.results.at("at_factor_of_safety.max_displacement"), 0.1);
  EXPECT_TRUE(std::filesystem::exists(out / "srf_1.00" / "summary.json"));
  EXPECT_TRUE(std::filesystem::exists(out / "srf_2.00" / "summary.json"));
  EXPECT_FALSE(std::filesystem::exists(out / "srf_3.00"));
  EXPECT_NE(
      testing_support::read_text(out / "summary.json").find("\"mode\": \"strength_reduction\""),
      std::string::npos);
}
