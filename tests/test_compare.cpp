// geosph compare: the variants of a case run as separate processes and are set side by side.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "apps/compare/compare.hpp"
#include "core/config.hpp"
#include "tests/output_files.hpp"

using namespace geosph;
namespace fs = std::filesystem;
using testing_support::read_text;

namespace {
CompareRequest request(const std::string& tag) {
  CompareRequest rq;
  rq.file = std::string(GEOSPH_SOURCE_DIR) + "/cases/narrow_leg/narrow_leg.yaml";
  rq.geosph = GEOSPH_BINARY;
  rq.out_dir =
      (fs::path(testing::TempDir()) / ("geosph_compare_" + tag + "_" + std::to_string(getpid())))
          .string();
  rq.quiet = true;
  rq.overwrite = true;
  return rq;
}
}  // namespace

TEST(Compare, ValuesSplitAtTopLevelCommas) {
  EXPECT_EQ(split_values("darcy,ergun"), (std::vector<std::string>{"darcy", "ergun"}));
  EXPECT_EQ(split_values("[0, 1],[1, 0]"), (std::vector<std::string>{"[0, 1]", "[1, 0]"}));
  EXPECT_EQ(split_values("'a,b',c"), (std::vector<std::string>{"'a,b'", "c"}));
  EXPECT_EQ(split_values("1"), (std::vector<std::string>{"1"}));
}

// Two variants in parallel, a fixed key beside them: one row each with the varied value, the
// cost, the chosen result, and the chosen probe of both in the overlay.
TEST(Compare, RunsEveryVariantAndTabulatesResultsAndCost) {
  CompareRequest rq = request("two");
  rq.sets = {"walls.0.refinement=1,2", "time.end=0.05"};
  rq.results = {"p_bottom"};
  rq.probes = {"level"};
  rq.jobs = 2;
  const CompareOutcome out = compare_case(rq);
  ASSERT_EQ(out.variants.size(), 2u);
  EXPECT_EQ(out.varied, (std::vector<std::string>{"walls.0.refinement"}));
  for (const auto& v : out.variants) {
    EXPECT_EQ(v.exit_code, 0) << read_text(fs::path(out.out_dir) / (v.folder + ".log"));
    EXPECT_GT(v.numbers.at("particle_steps_per_second"), 0.0);
    EXPECT_GT(v.numbers.at("wall_seconds_per_simulated_second"), 0.0);
    EXPECT_GT(v.numbers.at("results.p_bottom"), 0.0);
  }
  // The refined wall has more particles: the variants really differ.
  EXPECT_GT(out.variants[1].numbers.at("particles"), out.variants[0].numbers.at("particles"));
  const std::string csv = read_text(fs::path(out.out_dir) / "compare.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "variant,walls.0.refinement,status,particles,steps,wall_seconds,"
            "particle_steps_per_second,wall_seconds_per_simulated_second,p_bottom");
  EXPECT_NE(csv.find("variant_02,2,ok,"), std::string::npos) << csv;
  EXPECT_NE(read_text(fs::path(out.out_dir) / "compare.md").find("time.end=0.05"),
            std::string::npos);
  const std::string probes = read_text(fs::path(out.out_dir) / "compare_probes.csv");
  EXPECT_EQ(probes.substr(0, probes.find('\n')), "variant,t,level");
  EXPECT_NE(probes.find("variant_01,"), std::string::npos);
  EXPECT_NE(probes.find("variant_02,"), std::string::npos);
}

TEST(Compare, BadRequestsAreRefusedBeforeAnyRun) {
  auto error = [](CompareRequest rq) {
    try {
      compare_case(rq);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  CompareRequest rq = request("bad");
  rq.sets = {"time.end=0.05"};
  EXPECT_NE(error(rq).find("two or more values"), std::string::npos);
  rq.sets = {"walls.0.refinement=1,9"};
  const std::string bad = error(rq);
  EXPECT_NE(bad.find("walls.0.refinement"), std::string::npos) << bad;
  EXPECT_NE(bad.find("in the variant walls.0.refinement=9"), std::string::npos) << bad;
  rq.sets = {"walls.0.refinement=1,,2"};
  EXPECT_NE(error(rq).find("empty value"), std::string::npos);
  rq.sets = {"walls.0.refinement=1,2"};
  rq.probes = {"nope"};
  EXPECT_NE(error(rq).find("'nope' is not a probe"), std::string::npos);
  EXPECT_FALSE(fs::exists(fs::path(rq.out_dir) / "variant_01"));  // nothing ran
}
