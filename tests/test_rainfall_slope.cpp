// The rainfall-slope app's pieces: the section read from the shipped rain case (and refused where
// it does not make one), a short rain run that writes the app's results beside the run's own, and
// the states run side by side against Lu and Godt's factors of safety.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "apps/rainfall_slope/rainfall_slope.hpp"
#include "tests/case_runner.hpp"
#include "tests/output_files.hpp"

using namespace geosph;

namespace {
const std::string kRain =
    std::string(GEOSPH_SOURCE_DIR) + "/cases/infinite_slope/infinite_slope_rain.yaml";

std::string out_dir(const std::string& tag) {
  return (std::filesystem::path(testing::TempDir()) /
          ("geosph_" + tag + "_" + std::to_string(getpid())))
      .string();
}
}  // namespace

TEST(RainfallSlope, TheShippedSectionIsReadWithItsStates) {
  const RainfallSlopeSpec s = read_rainfall_slope(Config::load_file(kRain));
  EXPECT_EQ(s.soil, "soil");
  ASSERT_EQ(s.gauges.size(), 1u);
  EXPECT_EQ(s.gauges.front(), "surface_displacement");
  EXPECT_EQ(s.pressure_heads.size(), 2u);
  EXPECT_EQ(s.wetting_front, "wetting_front");
  EXPECT_DOUBLE_EQ(s.failure_displacement, 0.05);
  EXPECT_DOUBLE_EQ(s.time_scale, 1000.0);
  EXPECT_EQ(s.coupling, 0u);
  EXPECT_TRUE(s.has_dry);
  EXPECT_TRUE(s.has_saturated);
  EXPECT_EQ(s.saturated.pressure_head_yaml, "[[0, 0.58682], [0.58682, 0]]");
}

TEST(RainfallSlope, KeysThatDoNotMakeARainfallSlopeAreRefused) {
  auto message = [](const std::vector<std::string>& overrides) {
    return testing_support::config_error(kRain, overrides,
                                         [](const Config& c) { read_rainfall_slope(c); });
  };
  const std::vector<std::pair<std::string, std::string>> cases{
      {"rainfall_slope.gauges=[base_pressure_head]", "is a field_mean probe"},
      {"rainfall_slope.gauges=[crest]", "'crest' is not a probe of this case"},
      {"rainfall_slope.gauges=[]", "at least one displacement probe"},
      {"rainfall_slope.wetting_front=stored_water", "takes wetting_front probes"},
      {"rainfall_slope.onset_displacement=0.06", "below failure_displacement"},
      {"rainfall_slope.failure_displacement=-1", "rainfall_slope.failure_displacement"},
      {"rainfall_slope.soil=sand", "no soil layer named 'sand'"},
      {"couplings=[]", "needs a richards coupling"},
      {"rainfall_slope.states.saturated.pressure_head=null", "holds the soil at a pressure head"},
      {"rainfall_slope.states.dry.set=[k0]", "is not KEY=VALUE"},
      {"rainfall_slope.states.dry.factors.to=0.5", "to must not be below from"},
      {"rainfall_slope.tme_scale=10", "unknown key 'rainfall_slope.tme_scale'"},
  };
  for (const auto& [set, expected] : cases)
    EXPECT_NE(message({set}).find(expected), std::string::npos) << set << ": " << message({set});
  // Run as a strength-reduction case too: refused, naming the section.
  CaseRequest rq;
  rq.file = kRain;
  rq.overrides = {"strength_reduction={factors: {from: 1, to: 1}, probe: surface_displacement}"};
  rq.out_dir = out_dir("rain_both");
  rq.quiet = true;
  rq.overwrite = true;
  try {
    run_case(rq);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("not both"), std::string::npos) << e.what();
  }
}

// A short rain run: the app's csv (real time, suction), the slip surface and its summary.
TEST(RainfallSlope, AShortRunWritesTheAppsResults) {
  const auto out = testing_support::run_shipped_case(
      "infinite_slope/infinite_slope_rain.yaml",
      {"time.end=0.3", "output.frame_interval=1", "output.vtk=false"}, "rainfall_short");
  const std::filesystem::path dir(out.out_dir);
  const std::string summary = testing_support::read_text(dir / "summary.json");
  for (const char* key : {"\"mode\": \"rainfall_slope\"", "\"time_to_failure_s\": null",
                          "\"failure_gauge\": \"none\"", "\"at_start\"", "\"slip_surface\"",
                          "\"surface_pressure_head_suction_kPa\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  const std::string csv = testing_support::read_text(dir / "rainfall_slope.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t_s,t_h,surface_displacement_m,surface_pressure_head_m,"
            "surface_pressure_head_suction_kPa,base_pressure_head_m,base_pressure_head_suction_kPa,"
            "wetting_front_depth_m,largest_plastic_strain");
  EXPECT_TRUE(std::filesystem::exists(dir / "slip_surface.csv"));
  // The run's 0.3 s are 300 s of rain; the suction at the surface starts near gamma_w 1.46 m.
  const auto& s = out.report.series;
  EXPECT_NEAR(s.t.back() * 1000.0, 300.0, 1.0);
  EXPECT_NEAR(-9.81 * s.of("surface_pressure_head").front(), 14.3, 0.2);
  EXPECT_TRUE(std::isnan(out.results.at("rainfall_slope.time_to_failure")));
}

// The states side by side (coarse: sweeps that start one step below the factor that fails, 2 s
// a factor; release pass only):
// dry and saturated within 0.05 of Lu and Godt's FS (0.834 and (1 - gamma_w / gamma) 0.834 =
// 0.379 with the water table at the surface; REFERENCES 5), each a factor that held first, and
// the rain run's row. 0.86 and 0.40 measured (0.84 and 0.40 at the case's 4 s a factor).
TEST(RainfallSlope, StatesSideBySideAgainstLuAndGodt) {
  CaseRequest rq;
  rq.file = kRain;
  rq.overrides = {"rainfall_slope.states.dry.factors.from=0.80",
                  "rainfall_slope.states.saturated.factors.from=0.32",
                  "rainfall_slope.states.duration=2",
                  "time.end=0.2",
                  "output.vtk=false",
                  "output.hdf5=false"};
  rq.out_dir = out_dir("rainfall_states");
  rq.quiet = true;
  rq.overwrite = true;
  run_rainfall_slope_states(rq, {"dry", "saturated", "unsaturated"});
  const auto states = testing_support::read_text(std::filesystem::path(rq.out_dir) / "states.csv");
  auto fos = [&](const std::string& state) {
    const auto at = states.find("\n" + state + ",strength_reduction,");
    EXPECT_NE(at, std::string::npos) << states;
    return std::stod(states.substr(at + state.size() + 21));
  };
  const double rad = std::acos(-1.0) / 180.0;
  const double dry_fos = std::tan(35 * rad) / std::tan(40 * rad);
  EXPECT_NEAR(fos("dry"), dry_fos, 0.05);
  EXPECT_GT(fos("dry"), 0.80 + 1e-9) << "the first factor failed";
  EXPECT_NEAR(fos("saturated"), (1.0 - 9.81 / 18.0) * dry_fos, 0.05);
  EXPECT_GT(fos("saturated"), 0.32 + 1e-9) << "the first factor failed";
  EXPECT_NE(states.find("\nunsaturated,rain,,"), std::string::npos) << states;
}

TEST(RainfallSlope, UnknownOrRepeatedStatesAreRefused) {
  CaseRequest rq;
  rq.file = kRain;
  rq.out_dir = out_dir("rainfall_bad_states");
  rq.quiet = true;
  rq.overwrite = true;
  for (const auto& [states, expected] :
       std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"wet"}, "'wet' is not a state"}, {{"dry", "dry"}, "named twice"}}) {
    try {
      run_rainfall_slope_states(rq, states);
      ADD_FAILURE() << "no error";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
  rq.overrides = {"rainfall_slope.states={duration: 4}"};
  try {
    run_rainfall_slope_states(rq, {"saturated"});
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("give its strength reduction"), std::string::npos)
        << e.what();
  }
}

// The command: a case without the section, a state that is not one and --states given to run
// exit 2 naming what is wrong; a short run exits 0 and plots its gauges.
TEST(RainfallSlope, TheCommandSaysWhatIsWrongAndPlotsWhatItRan) {
  const std::string geosph = GEOSPH_BINARY;
  const std::string log = out_dir("rainfall_cli") + ".log";
  auto run = [&](const std::string& args) {
    const int rc = std::system((geosph + " " + args + " > " + log + " 2>&1").c_str());
    return WEXITSTATUS(rc);
  };
  const std::string dry_case =
      std::string(GEOSPH_SOURCE_DIR) + "/cases/infinite_slope/infinite_slope.yaml";
  EXPECT_EQ(run("rainfall-slope " + dry_case), 2);
  EXPECT_NE(testing_support::read_text(log).find("needs a rainfall_slope section"),
            std::string::npos)
      << testing_support::read_text(log);
  EXPECT_EQ(run("rainfall-slope " + kRain + " --states dry,wet"), 2);
  EXPECT_NE(testing_support::read_text(log).find("'wet' is not a state"), std::string::npos);
  EXPECT_EQ(run("run " + kRain + " --states dry"), 2);
  const std::string out = out_dir("rainfall_cli_run");
  EXPECT_EQ(run("rainfall-slope " + kRain + " --overwrite --threads 1 --out " + out +
                " --set time.end=0.1 --set output.vtk=false"),
            0)
      << testing_support::read_text(log);
  EXPECT_NE(testing_support::read_text(log).find("no gauge passed 0.05 m"), std::string::npos)
      << testing_support::read_text(log);
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out) / "rainfall_slope.png"));
}

// A run that stops (gravity turned up and away: the soil leaves the domain in 200 steps) still
// writes the app's csv, slip surface and summary from the probes it has, says why it stopped,
// and the error goes on.
TEST(RainfallSlope, ARunThatStopsStillReports) {
  CaseRequest rq;
  rq.file = kRain;
  rq.overrides = {"gravity=[0, 2000]", "time.end=0.3", "output.vtk=false"};
  rq.out_dir = out_dir("rainfall_stop");
  rq.quiet = true;
  rq.overwrite = true;
  EXPECT_THROW(run_case(rq), SimulationError);
  const std::filesystem::path dir(rq.out_dir);
  const std::string summary = testing_support::read_text(dir / "summary.json");
  EXPECT_NE(summary.find("\"stopped\": \"step"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"mode\": \"rainfall_slope\""), std::string::npos);
  EXPECT_NE(summary.find("\"at_start\""), std::string::npos);  // some samples were read back
  EXPECT_TRUE(std::filesystem::exists(dir / "rainfall_slope.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "slip_surface.csv"));
}
