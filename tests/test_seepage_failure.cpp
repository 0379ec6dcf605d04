// The seepage-failure app's pieces: the onset of heave found in probe series, the section's
// keys read from the shipped flume (and refused where they do not make a flume), and a short run
// that writes the app's results beside the run's own.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "apps/seepage_failure/seepage_failure.hpp"
#include "tests/case_runner.hpp"
#include "tests/output_files.hpp"

using namespace geosph;

namespace {
const std::string kFlume =
    std::string(GEOSPH_SOURCE_DIR) + "/cases/sheet_pile_heave/sheet_pile_heave.yaml";

// The prism's stress rises linearly from -200 Pa to +10 Pa as the head goes 0 -> 0.21 m; its
// surface stays put until the head passes 0.19 m, then climbs 1 mm per 0.01 m of head.
struct Series {
  std::vector<double> t, head, stress, surface;
};
Series ramp(double blip_at = -1.0) {
  Series s;
  for (int k = 0; k <= 210; ++k) {
    const double h = 0.001 * k;
    s.t.push_back(0.01 * k);
    s.head.push_back(h);
    s.stress.push_back(-200.0 + 1000.0 * h);
    double up = h > 0.19 ? 0.1 * (h - 0.19) : 0.0;
    if (std::fabs(h - blip_at) < 1e-9) up = 0.005;  // one sample that jumps up and falls back
    s.surface.push_back(0.07 + up);
  }
  return s;
}
}  // namespace

TEST(SeepageFailure, OnsetFromThePrismsStressAndSurface) {
  Series s = ramp(0.1);
  s.stress[100] = 0.0;  // one sample's jump (at h = 0.1) is no onset
  s.stress[101] = -500.0;
  const HeaveOnset h = detect_heave(s.t, s.head, s.stress, s.surface, 0.1, 0.001);
  // -200 + 1000 h >= -20 from h = 0.18 (the median of five samples: from the first whose
  // neighbours are there too); the surface 1 mm up from h = 0.2 (the blip at 0.1 fell back, so
  // it does not count).
  EXPECT_NEAR(h.stress_head, 0.18, 1e-9);
  EXPECT_NEAR(h.stress_time, 1.8, 1e-9);
  EXPECT_NEAR(h.rise_head, 0.2, 1e-9);
  // Nothing happens: both NaN.
  const Series calm = ramp();
  std::vector<double> low(calm.stress.size(), -200.0), flat(calm.surface.size(), 0.07);
  const HeaveOnset none = detect_heave(calm.t, calm.head, low, flat, 0.1, 0.001);
  EXPECT_TRUE(std::isnan(none.stress_head));
  EXPECT_TRUE(std::isnan(none.rise_head));
}

TEST(SeepageFailure, TheShippedFlumeIsReadFromItsWallsAndReservoirs) {
  const Config root = Config::load_file(kFlume);
  const SeepageFailureSpec s = read_seepage_failure(root);
  EXPECT_EQ(s.soil, "soil");
  EXPECT_EQ(s.water, "water");
  EXPECT_DOUBLE_EQ(s.section.pile_x, 0.0);
  EXPECT_DOUBLE_EQ(s.section.pile_tip, 0.03);
  EXPECT_NEAR(s.section.pile_thickness, 0.01, 1e-12);  // two rows at dx = 5 mm
  EXPECT_TRUE(s.section.upstream_on_right);
  EXPECT_NEAR(s.section.embedment(), 0.04, 1e-12);
  EXPECT_NEAR(s.buoyant_ratio, 1.0725, 1e-9);  // (2.65 - 1)(1 - 0.35)
  EXPECT_GT(s.upstream_probe_x, 0.0);
  EXPECT_LT(s.downstream_probe_x, 0.0);
}

TEST(SeepageFailure, KeysThatDoNotMakeAFlumeAreRefused) {
  auto message = [](const std::vector<std::string>& overrides) {
    return testing_support::config_error(kFlume, overrides,
                                         [](const Config& c) { read_seepage_failure(c); });
  };

  EXPECT_NE(message({"seepage_failure.pile=base"}).find("segment"), std::string::npos);
  EXPECT_NE(message({"seepage_failure.pile=sheet"}).find("seepage_failure.pile"),
            std::string::npos);
  EXPECT_NE(message({"seepage_failure.downstream=upstream"}).find("either side"),
            std::string::npos);
  EXPECT_NE(message({"seepage_failure.flume.downstream_surface=0.02"}).find("tip"),
            std::string::npos);
  EXPECT_NE(message({"seepage_failure.flume.right=0.251"}).find("no error"), std::string::npos);
  // The grid cannot take 0.251 m: a case error when the app checks the section.
  try {
    check_seepage_failure(Config::load_file(kFlume, {"seepage_failure.flume.right=0.251"}));
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("whole number"), std::string::npos) << e.what();
  }
}

TEST(SeepageFailure, AShortRunWritesTheAppsResults) {
  const auto out =
      testing_support::run_shipped_case("sheet_pile_heave/sheet_pile_heave.yaml",
                                        {"time.end=0.001", "output.frame_interval=1"}, "heave");
  const std::filesystem::path dir(out.out_dir);
  const std::string summary = testing_support::read_text(dir / "summary.json");
  for (const char* key :
       {"\"mode\": \"seepage_failure\"", "\"flow_net\"", "\"critical_head_by_stress\"",
        "\"flow_net_thin_sheet\"", "\"critical_head_by_prism\"", "\"timeline\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  EXPECT_NE(summary.find("\"mode\": \"none\""), std::string::npos);  // no head difference yet
  EXPECT_TRUE(std::filesystem::exists(dir / "flow_net.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "flow_net_thin_sheet.csv"));
  const std::string probes = testing_support::read_text(dir / "probes.csv");
  EXPECT_NE(probes.find("heave_prism_base_stress"), std::string::npos);
  // The prism's base (two rows above the tip, D - dx deep on average) starts under the
  // buoyant weight above it: -gamma' (D - dx) = -368 Pa.
  EXPECT_NEAR(out.report.series.of("heave_prism_base_stress").front(), -1.0725 * 9810 * 0.035,
              0.02 * 368);
  EXPECT_NEAR(out.results.at("seepage_failure.flow_net_critical_head"), 0.204, 0.002);
}

// A time step far beyond the stable one (CFL 0.95) blows up within 160 steps: the app still
// writes its summary from the probes it has, says why the run stopped, and the error goes on.
TEST(SeepageFailure, ARunThatStopsStillReports) {
  const std::string dir = (std::filesystem::path(testing::TempDir()) /
                           ("geosph_heave_stop_" + std::to_string(getpid())))
                              .string();
  CaseRequest rq;
  rq.file = kFlume;
  rq.overrides = {"time.cfl=0.95", "time.end=0.03", "output.probe_interval=0.0002"};
  rq.out_dir = dir;
  rq.quiet = true;
  rq.overwrite = true;
  EXPECT_THROW(run_case(rq), SimulationError);
  const std::string summary =
      testing_support::read_text(std::filesystem::path(dir) / "summary.json");
  EXPECT_NE(summary.find("\"stopped\""), std::string::npos);
  EXPECT_NE(summary.find("\"critical_head_by_prism\""), std::string::npos);
  EXPECT_NE(summary.find("\"end\""), std::string::npos);  // some samples were read back
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / "flow_net.csv"));
}
