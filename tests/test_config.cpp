// Case loading: every bad input in tests/bad_cases gives its expected message (file, line,
// column, key) and never a crash; every shipped case validates; --set overrides are checked.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "apps/case/run_case.hpp"
#include "core/config.hpp"

using namespace geosph;
namespace fs = std::filesystem;

namespace {
std::string expected_message(const fs::path& file) {
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  const std::string tag = "# expect: ";
  return first.rfind(tag, 0) == 0 ? first.substr(tag.size()) : std::string();
}
}  // namespace

TEST(BadCases, EachGivesItsMessage) {
  const fs::path dir = fs::path(GEOSPH_SOURCE_DIR) / "tests" / "bad_cases";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    const std::string expect = expected_message(entry.path());
    ASSERT_FALSE(expect.empty()) << entry.path() << " has no '# expect:' line";
    try {
      check_case(entry.path().string(), {});
      ADD_FAILURE() << entry.path().filename() << ": accepted, expected: " << expect;
    } catch (const ConfigError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind(entry.path().string(), 0), 0u)
          << "message does not start with the file: " << msg;
      EXPECT_NE(msg.find(expect), std::string::npos)
          << entry.path().filename() << "\n  got:      " << msg << "\n  expected: " << expect;
    } catch (const std::exception& e) {
      ADD_FAILURE() << entry.path().filename() << ": not a ConfigError: " << e.what();
    }
  }
  EXPECT_GE(count, 30);
}

TEST(ShippedCases, AllValidate) {
  int count = 0;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(GEOSPH_SOURCE_DIR) / "cases")) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    EXPECT_NO_THROW(check_case(entry.path().string(), {})) << entry.path();
  }
  EXPECT_GE(count, 4);
}

TEST(Overrides, SetChangesAValueAndIsValidated) {
  const std::string file = std::string(GEOSPH_SOURCE_DIR) + "/cases/hydrostatic/hydrostatic.yaml";
  const Config c =
      Config::load_file(file, {"particles.dx=0.05", "phases.water.eos.sound_speed=40"});
  EXPECT_DOUBLE_EQ(c.child("particles").number("dx"), 0.05);
  try {
    check_case(file, {"particles.dx=-1"});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(
        std::string(e.what()).find("--set particles.dx: key 'particles.dx': expected a number > 0"),
        std::string::npos)
        << e.what();
  }
  try {
    check_case(file, {"particles.dxx=0.01"});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(
        std::string(e.what()).find("unknown key 'particles.dxx' (did you mean 'particles.dx'?)"),
        std::string::npos)
        << e.what();
  }
  EXPECT_THROW(Config::load_file(file, {"no_equals_sign"}), ConfigError);
  EXPECT_THROW(Config::load_file(file, {"walls.7.layers=2"}), ConfigError);
  EXPECT_NO_THROW(check_case(file, {"walls.0.layers=4"}));
}

TEST(Config, ResolvedCaseRecordsDefaults) {
  const Config c = Config::load_string("a: 1\nb: {c: 2}\n");
  EXPECT_DOUBLE_EQ(c.number("a"), 1.0);
  EXPECT_DOUBLE_EQ(c.child("b").number("c"), 2.0);
  EXPECT_DOUBLE_EQ(c.number("d", 7.0), 7.0);
  EXPECT_EQ(c.resolved().at("a"), "1");
  EXPECT_EQ(c.resolved().at("b.c"), "2");
  EXPECT_EQ(c.resolved().at("d"), "7  # default");
}

TEST(Config, MissingFileIsAClearError) {
  try {
    check_case("/nonexistent/case.yaml", {});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/case.yaml: cannot open the case file");
  }
}

TEST(Geometry, PolylineWallBuildsWithSharedCornersOnce) {
  const std::string file = (fs::path(testing::TempDir()) / "geosph_polyline.yaml").string();
  {
    std::ofstream out(file);
    out << "name: poly\nparticles: {dx: 0.05}\ntime: {end: 0.01}\n"
           "phases:\n  - name: water\n    model: water\n    eos: {model: tait, sound_speed: 20}\n"
           "    blocks:\n      - {min: [0, 0], max: [0.5, 0.5]}\n"
           "walls:\n  - {name: tank, box: {min: [0, 0], max: [1, 1], open: [top]}}\n"
           "  - {name: step, layers: 1, polyline: {points: [[0.6, 0.3], [0.8, 0.3], [0.8, "
           "0.6]]}}\n";
  }
  CaseRequest rq;
  rq.file = file;
  rq.out_dir = (fs::path(testing::TempDir()) / "geosph_polyline").string();
  rq.quiet = true;
  rq.overwrite = true;  // the folder of an earlier test run
  const auto out = run_case(rq);
  EXPECT_EQ(out.results.count("step_crossings"), 1u);
  EXPECT_EQ(out.results.at("step_crossings"), 0.0);
}
