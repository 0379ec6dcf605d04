// The seepage-failure app on an embankment: the steady line and its time found in probe series,
// the section read from the shipped case (and refused where it is not one), and a short run that
// writes the app's results and the flow net's line beside the run's own.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "apps/seepage_failure/embankment.hpp"
#include "tests/case_runner.hpp"
#include "tests/output_files.hpp"

using namespace geosph;

namespace {
const std::string kEmbankment =
    std::string(GEOSPH_SOURCE_DIR) + "/cases/embankment_seepage/embankment_seepage.yaml";
}  // namespace

// Two stations rise as 1 - exp(-t / tau) towards 0.2 m and 0.1 m (tau = 1 s, 2 s), the first
// with no water until t = 0.5 s; sampled every 0.1 s to t = 20 s.
TEST(Embankment, SteadyLineAndTheTimeItWasReached) {
  std::vector<double> t;
  std::vector<std::vector<double>> at(2);
  for (int k = 0; k <= 200; ++k) {
    const double s = 0.1 * k;
    t.push_back(s);
    at[0].push_back(s < 0.5 ? NAN : 0.2 * (1.0 - std::exp(-s)));
    at[1].push_back(0.1 * (1.0 - std::exp(-s / 2.0)));
  }
  const SteadyLine line = steady_line(t, at, 2.0, 0.001);
  EXPECT_NEAR(line.line[0], 0.2, 1e-6);
  EXPECT_NEAR(line.line[1], 0.1, 1e-4);  // the mean over 18-20 s
  // The slower station decides: within 1 mm of its end from 0.1 exp(-t / 2) <= 0.001, t = 9.2 s.
  EXPECT_NEAR(line.steady_time, 9.3, 0.1 + 1e-9);
  // A band nothing stays in: never steady.
  EXPECT_TRUE(std::isnan(steady_line(t, at, 2.0, 0.0).steady_time));
  // No water at a station at the end: no line there, never steady.
  at[0].back() = NAN;
  at[0][199] = NAN;
  const SteadyLine dry = steady_line(t, at, 0.15, 0.001);
  EXPECT_TRUE(std::isnan(dry.line[0]));
  EXPECT_TRUE(std::isnan(dry.steady_time));
}

TEST(Embankment, TheShippedSectionIsReadFromItsSoilBlockAndReservoir) {
  const EmbankmentSpec s = read_embankment(Config::load_file(kEmbankment));
  ASSERT_EQ(s.section.surface.size(), 4u);
  EXPECT_DOUBLE_EQ(s.section.surface[1][0], 0.4);
  EXPECT_DOUBLE_EQ(s.section.surface[1][1], 0.4);
  EXPECT_DOUBLE_EQ(s.section.base, 0.0);
  EXPECT_DOUBLE_EQ(s.section.upstream_level, 0.3);
  EXPECT_DOUBLE_EQ(s.section.downstream_level, 0.0);
  EXPECT_EQ(s.stations.size(), 8u);
  EXPECT_DOUBLE_EQ(s.time_scale, 100.0);
  EXPECT_DOUBLE_EQ(s.flow_net_spacing, 0.005);  // dx / 4
  auto message = [](const std::vector<std::string>& overrides) {
    return testing_support::config_error(kEmbankment, overrides,
                                         [](const Config& c) { check_embankment(c); });
  };

  EXPECT_NE(message({"seepage_failure.upstream=drain"}).find("no reservoir"), std::string::npos);
  EXPECT_NE(message({"boundaries.0.level=[[0, 0.1], [10, 0.3]]"}).find("one held level"),
            std::string::npos);
  EXPECT_NE(message({"seepage_failure.embankment.stations=[0.5, 1.3]"}).find("inside the section"),
            std::string::npos);
  EXPECT_NE(message({"seepage_failure.embankment.stations=[]"}).find("stations"),
            std::string::npos);
  EXPECT_NE(message({"seepage_failure.flow_net_spacing=0.007"}).find("whole number"),
            std::string::npos);
}

TEST(Embankment, AShortRunWritesTheAppsResults) {
  const auto out = testing_support::run_shipped_case(
      "embankment_seepage/embankment_seepage.yaml",
      {"particles.dx=0.02", "time.end=0.01", "output.frame_interval=1",
       "seepage_failure.final_window=0.005", "seepage_failure.flow_net_spacing=0.01"},
      "embankment");
  const std::filesystem::path dir(out.out_dir);
  const std::string summary = testing_support::read_text(dir / "summary.json");
  for (const char* key : {"\"mode\": \"embankment_seepage\"", "\"flow_net_line\"",
                          "\"time_to_steady_state\"", "\"discharge_per_conductivity\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  EXPECT_TRUE(std::filesystem::exists(dir / "flow_net.csv"));
  const std::string line = testing_support::read_text(dir / "phreatic_line.csv");
  EXPECT_EQ(line.rfind("x,phreatic_line,flow_net_line\n", 0), 0u);
  EXPECT_NE(testing_support::read_text(dir / "probes.csv").find("phreatic_line_7"),
            std::string::npos);
  // No water has reached the stations yet: no line, no steady state.
  EXPECT_TRUE(std::isnan(out.results.at("seepage_failure.largest_line_error")));
}

// A time step far beyond the stable one (CFL 0.95) blows up: the app still writes its summary
// from the probes it has, says why the run stopped, and the error goes on.
TEST(Embankment, ARunThatStopsStillReports) {
  const std::string dir = (std::filesystem::path(testing::TempDir()) /
                           ("geosph_embankment_stop_" + std::to_string(getpid())))
                              .string();
  CaseRequest rq;
  rq.file = kEmbankment;
  rq.overrides = {"time.cfl=0.95", "time.end=0.2", "output.probe_interval=0.001",
                  "seepage_failure.final_window=0.01", "seepage_failure.flow_net_spacing=0.01"};
  rq.out_dir = dir;
  rq.quiet = true;
  rq.overwrite = true;
  EXPECT_THROW(run_case(rq), SimulationError);
  const std::string summary =
      testing_support::read_text(std::filesystem::path(dir) / "summary.json");
  EXPECT_NE(summary.find("\"stopped\""), std::string::npos);
  EXPECT_NE(summary.find("\"flow_net_line\""), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / "phreatic_line.csv"));
}
