// Coarse saturated soil-water benchmarks (REFERENCES.md section 4); full-resolution figures in
// docs/VALIDATION.md.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "apps/case/run_case.hpp"

using namespace geosph;

namespace {
CaseOutcome run(const std::string& rel, std::vector<std::string> overrides,
                const std::string& tag) {
  CaseRequest rq;
  rq.file = std::string(GEOSPH_SOURCE_DIR) + "/cases/" + rel;
  rq.overrides = std::move(overrides);
  rq.out_dir = (std::filesystem::path(testing::TempDir()) /
                ("geosph_seepage_" + tag + "_" + std::to_string(getpid())))
                   .string();
  rq.quiet = true;
  return run_case(rq);
}
double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}
}  // namespace

// Submerged soil at rest: p_w = gamma_w (d + h_water) within the hydrostatic tolerance (L2 < 2 %,
// REFERENCES 2) throughout, and the mudline and the water surface stay put.
TEST(SubmergedSoil, PorePressureHydrostaticAndMudlineStill) {
  const auto r = run("submerged_soil/submerged_soil.yaml", {"particles.dx=0.04"}, "coarse");
  EXPECT_LT(r.results.at("max_pore_pressure_error"), 0.02);
  EXPECT_NEAR(r.results.at("mudline"), 0.6, 1e-3);
  EXPECT_NEAR(r.results.at("water_level"), 1.0, 0.02);  // half a spacing
}

// sigma'_v = -gamma' d, sigma'_h = K0 sigma'_v: both errors fall as dx is refined, sigma'_v
// below 10 % (the dry column's bound; with the full instead of the buoyant weight it would be
// 64 % off).
TEST(SubmergedSoil, EffectiveStressErrorFallsWithResolution) {
  const auto coarse = run("submerged_soil/submerged_soil.yaml", {"particles.dx=0.04"}, "c");
  const auto fine = run("submerged_soil/submerged_soil.yaml", {"particles.dx=0.02"}, "f");
  for (const char* p : {"sigma_v_error", "sigma_h_error"})
    EXPECT_LT(mean(fine.report.series.of(p)), mean(coarse.report.series.of(p))) << p;
  EXPECT_LT(fine.results.at("max_sigma_v_error"), 0.1);
  EXPECT_LT(fine.results.at("max_pore_pressure_error"), 0.02);
}

// Both effective stresses within the dry column's 10 % at dx = 0.01 m (met: docs/VALIDATION.md);
// about three minutes on one core, so run by hand with --gtest_also_run_disabled_tests.
TEST(SubmergedSoil, DISABLED_EffectiveStressWithinTenPercentAtFineResolution) {
  const auto fine = run("submerged_soil/submerged_soil.yaml", {"particles.dx=0.01"}, "k0");
  EXPECT_LT(fine.results.at("max_sigma_v_error"), 0.1);
  EXPECT_LT(fine.results.at("max_sigma_h_error"), 0.1);
  EXPECT_LT(fine.results.at("max_pore_pressure_error"), 0.02);
}
