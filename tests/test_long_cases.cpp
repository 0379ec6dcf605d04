// Benchmarks too long for CI (minutes each on one core), under the ctest label `long`: configure
// with -DGEOSPH_LONG_TESTS=ON and run `ctest --test-dir build -L long` (docs/VALIDATION.md).
#include <gtest/gtest.h>

#include "tests/consolidation_scores.hpp"

using namespace geosph;
using testing_support::terzaghi_scores;

// Terzaghi consolidation at k = 1e-4 m/s, ten times longer than the ctest one at the same CFL
// time step: with the renormalised density diffusion the pore water carries no numerical seepage
// (k_delta = n delta h gamma_w / (rho0 c0), about 1.7e-5 m/s here, a sixth of k) and U by the
// settlement is within REFERENCES 4's 0.02; with the hydrostatic form it is +0.025 / +0.033 at
// Tv = 0.05 / 0.197 (docs/VALIDATION.md).
TEST(ConsolidationLong, TerzaghiAtLowConductivityWithRenormalisedDiffusion) {
  for (const auto& c :
       terzaghi_scores(1e-4, {"phases.water.density_diffusion_gradient=renormalised"})) {
    EXPECT_NEAR(c.by_settlement, c.terzaghi, 0.02) << "Tv " << c.tv;
    EXPECT_LT(c.isochrone_l2, 0.05) << "Tv " << c.tv;
    EXPECT_LT(c.total_stress_l2, 0.05) << "Tv " << c.tv;
  }
}
