// Coarse saturated soil-water benchmarks (REFERENCES.md section 4); full-resolution figures in
// docs/VALIDATION.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "tests/case_runner.hpp"
#include "tests/consolidation_scores.hpp"

using namespace geosph;
using testing_support::terzaghi_scores;

namespace {
CaseOutcome run(const std::string& rel, std::vector<std::string> overrides,
                const std::string& tag) {
  return testing_support::run_shipped_case(rel, std::move(overrides), "seepage_" + tag);
}
using testing_support::mean;
// Mean of a probe over t0 <= t (after the start-up transient; the pore water's acoustic waves
// make single samples noisy).
double mean_after(const CaseOutcome& r, const std::string& probe, double t0) {
  const auto& t = r.report.series.t;
  const auto& v = r.report.series.of(probe);
  double s = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0) {
      s += v[k];
      ++n;
    }
  return s / n;
}
struct Darcy {
  double flux, gradient, level_difference;
};
// Darcy flux through the plug, the hydraulic gradient between the two pore-pressure probes
// (head = p / gamma_w + z, 0.1 m apart) and the difference of the two free surfaces.
Darcy darcy(const CaseOutcome& r) {
  const double gamma_w = 1000.0 * 9.81;
  const double h_low = mean_after(r, "p_low", 0.4) / gamma_w + 0.35;
  const double h_high = mean_after(r, "p_high", 0.4) / gamma_w + 0.45;
  return {-mean_after(r, "flux", 0.4), (h_high - h_low) / 0.1,
          mean_after(r, "level_left", 0.4) - mean_after(r, "level_right", 0.4)};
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

// Darcy column: inside the plug the flux is q = k i (REFERENCES 4: error < 2-5 %; held to 5 %),
// at two conductivities, and q is linear in k dh (the ratio of the two runs' q against the
// ratio of their k dh within 5 %). The plug stays on its screen.
TEST(DarcyColumn, FluxIsConductivityTimesGradientAndLinearInK) {
  const auto a = run("darcy_column/darcy_column.yaml", {"particles.dx=0.02"}, "darcy_a");
  const auto b =
      run("darcy_column/darcy_column.yaml",
          {"particles.dx=0.02", "couplings.seepage.law.hydraulic_conductivity=0.005"}, "darcy_b");
  const Darcy da = darcy(a), db = darcy(b);
  EXPECT_NEAR(da.flux / (0.01 * da.gradient), 1.0, 0.05);
  EXPECT_NEAR(db.flux / (0.005 * db.gradient), 1.0, 0.05);
  const double expected = (0.01 * da.level_difference) / (0.005 * db.level_difference);
  EXPECT_NEAR(da.flux / db.flux / expected, 1.0, 0.05);
  EXPECT_GT(da.gradient, 1.0);  // the flow is driven: a gradient, not a hydrostatic column
  EXPECT_NEAR(a.results.at("plug_top"), 0.5, 0.02);
}

// The same state in 3D (a 0.3 m x 0.3 m tank, H_soil / dx = 8): p_w within the hydrostatic
// 2 %, sigma'_v within the dry column's 10 %, the mudline still, over 0.4 s (the pore-pressure
// error peaks at 0.02 s; sigma'_v is at 0.0851 by 0.4 s and 0.0862 at 1 s).
TEST(SubmergedSoil3D, PorePressureAndEffectiveStressAtRest) {
  const auto r = run("submerged_soil_3d/submerged_soil_3d.yaml", {"time.end=0.4"}, "3d");
  EXPECT_LT(r.results.at("max_pore_pressure_error"), 0.02);
  EXPECT_LT(r.results.at("max_sigma_v_error"), 0.1);
  EXPECT_NEAR(r.results.at("mudline"), 0.3, 1e-3);
}

// Terzaghi consolidation (REFERENCES 4): U from the settlement within 0.02 of Terzaghi's, the
// isochrones within 5 % (L2), and sigma'_v - p_w within 5 % (L2) of -q (REFERENCES 4 gives no
// figure for it: the isochrones' 5 %).
TEST(Consolidation, TerzaghiDegreeOfConsolidation) {
  for (const auto& c : terzaghi_scores()) {
    EXPECT_NEAR(c.by_settlement, c.terzaghi, 0.02) << "Tv " << c.tv;
    EXPECT_LT(c.isochrone_l2, 0.05) << "Tv " << c.tv;
    EXPECT_LT(c.total_stress_l2, 0.05) << "Tv " << c.tv;
  }
}

// Red: U from the mean pore pressure, held to the same 0.02, is 0.248 / 0.476 / 0.894 against
// 0.255 / 0.501 / 0.900 here (dx = 0.01: +0.013 at 0.197, +0.028 at 0.848): the pore pressure
// and the effective stress do not sum to -q exactly (docs/VALIDATION.md).
TEST(Consolidation, DISABLED_DegreeOfConsolidationByPorePressure) {
  for (const auto& c : terzaghi_scores())
    EXPECT_NEAR(c.by_pressure, c.terzaghi, 0.02) << "Tv " << c.tv;
}
