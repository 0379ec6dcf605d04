// Periodic domains on whole runs: an infinite elastic slope (a strip periodic along x under
// tilted gravity) on a no-slip base stands with the layer's shear sigma_xz = rho g_x (H - z), and
// a strip on a free-slip base slides through the seam at g sin(b), whole and inside its period.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "apps/case/case_builder.hpp"
#include "tests/case_runner.hpp"

using namespace geosph;
using testing_support::build_from_text;

namespace {
constexpr double kG = 9.81, kDensity = 2000.0, kDx = 0.05, kDepth = 0.5, kPeriod = 0.5;

std::string strip_case(double slope_deg, const std::string& slip, const std::string& domain) {
  const double b = slope_deg * std::numbers::pi / 180.0;
  return "name: strip\nparticles: {dx: 0.05}\ngravity: [" + std::to_string(kG * std::sin(b)) +
         ", " + std::to_string(-kG * std::cos(b)) + "]\ndomain: " + domain + R"(
time: {end: 1.0, cfl: 0.2}
phases:
  - {name: soil, model: soil, density: 2000,
     law: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3},
     artificial_stress: {epsilon: 0.5, exponent: 2.55}, viscosity: {alpha: 0.1, beta: 0},
     initial_stress: {model: k0, k0: 2.0}, blocks: [{min: [0, 0], max: [0.5, 0.5]}]}
walls:
  - {name: base, holds: [soil], slip: )" +
         slip + R"(, block: {min: [0, -0.15], max: [0.5, 0.0], normal: [0, 1]}}
)";
}
const std::string kPeriodicX = "{min: [0, -0.3], max: [0.5, 1.0], periodic: [x]}";
}  // namespace

TEST(Periodic, InfiniteElasticSlopeStandsWithItsShear) {
  const double b = 30.0 * std::numbers::pi / 180.0;
  auto cs = build_from_text(strip_case(30.0, "no_slip", kPeriodicX), "strip.yaml");
  auto& w = cs->sim.world;
  while (w.t < 0.3) cs->sim.step();
  const auto& L = w.layers[w.layer_index("soil")];
  const auto& stress = L.tensor("stress");
  // Row means of sigma_xz against rho g_x (H - z) at the row's depth, below the surface row
  // (its kernel is cut by the surface); every row within 5 % of the exact value.
  const int rows = static_cast<int>(std::lround(kDepth / kDx));
  for (int r = 0; r + 1 < rows; ++r) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < L.size(); ++i)
      if (std::lround(L.x[i][1] / kDx - 0.5) == r) sum += stress[i](0, 1), ++n;
    ASSERT_GT(n, 0);
    const double z = (r + 0.5) * kDx;
    const double exact = kDensity * kG * std::sin(b) * (kDepth - z);
    EXPECT_NEAR(sum / n, exact, 0.05 * exact) << "row " << r;
  }
  for (std::size_t i = 0; i < L.size(); ++i) EXPECT_LT(L.v[i].norm(), 1e-2) << "particle " << i;
}

TEST(Periodic, StripSlidesThroughTheSeamWholeOnAFreeSlipBase) {
  const double b = 20.0 * std::numbers::pi / 180.0;
  auto cs = build_from_text(strip_case(20.0, "free_slip", kPeriodicX), "strip.yaml");
  auto& w = cs->sim.world;
  const auto& L = w.layers[w.layer_index("soil")];
  const std::size_t n = L.size();
  double volume0 = 0.0;
  for (std::size_t i = 0; i < n; ++i) volume0 += L.m[i] / L.rho[i];
  while (w.t < 0.7) cs->sim.step();  // 0.80 m down the slope: past the seam
  double vx = 0.0, volume = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    vx += L.v[i][0] / static_cast<double>(n);
    volume += L.m[i] / L.rho[i];
    EXPECT_GE(L.x[i][0], 0.0);
    EXPECT_LT(L.x[i][0], kPeriod);
    EXPECT_NEAR(L.x[i][1], std::round(L.x[i][1] / kDx - 0.5) * kDx + 0.5 * kDx, 0.1 * kDx)
        << "the strip keeps its rows";
  }
  EXPECT_EQ(L.size(), n);
  EXPECT_NEAR(vx, kG * std::sin(b) * w.t, 0.02 * kG * std::sin(b) * w.t);
  EXPECT_NEAR(volume, volume0, 1e-3 * volume0);
}

TEST(Periodic, BadPeriodsAreNamed) {
  const auto error = [](const std::string& domain) {
    try {
      build_from_text(strip_case(0.0, "no_slip", domain), "strip.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("{min: [0, -0.3], max: [0.5, 1.0], periodic: [w]}").find("'w' is not an axis"),
            std::string::npos);
  EXPECT_NE(error("{min: [0, -0.3], max: [0.52, 1.0], periodic: [x]}").find("whole number"),
            std::string::npos);
  EXPECT_NE(
      error("{min: [0.35, -0.3], max: [0.5, 1.0], periodic: [x]}").find("three kernel supports"),
      std::string::npos);
}
