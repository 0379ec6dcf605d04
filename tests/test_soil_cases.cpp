// Coarse soil benchmarks (REFERENCES.md section 3); full-resolution figures in docs/VALIDATION.md.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "apps/case/run_case.hpp"

using namespace geosph;

namespace {
CaseOutcome run(const std::string& rel, std::vector<std::string> overrides, const std::string& tag) {
  CaseRequest rq;
  rq.file = std::string(GEOSPH_SOURCE_DIR) + "/cases/" + rel;
  rq.overrides = std::move(overrides);
  rq.out_dir = (std::filesystem::path(testing::TempDir()) / ("geosph_soil_" + tag + "_" + std::to_string(getpid())))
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

// Column at rest: sigma_v = -rho g (H - z), sigma_h = K0 sigma_v; the normalised L2 error falls
// as dx is refined, and the column stands (no blow-up, the top stays at H).
TEST(SoilColumnAtRest, ErrorFallsWithResolution) {
  const auto coarse = run("soil_column_at_rest/soil_column_at_rest.yaml", {"particles.dx=0.05"}, "coarse");
  const auto fine = run("soil_column_at_rest/soil_column_at_rest.yaml", {"particles.dx=0.025"}, "fine");
  for (const char* p : {"sigma_v_error", "sigma_h_error"}) {
    const double e_coarse = mean(coarse.report.series.of(p)), e_fine = mean(fine.report.series.of(p));
    EXPECT_LT(e_fine, e_coarse) << p;
    EXPECT_LT(fine.results.at(std::string("max_") + std::string(p).substr(0, 7) + "_error"), 0.1) << p;
  }
  EXPECT_NEAR(fine.results.at("top"), 1.0, 1e-3);
  EXPECT_NEAR(coarse.results.at("top"), 1.0, 1e-3);
}
