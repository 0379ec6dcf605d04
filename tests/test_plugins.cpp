// A soil law from a user's shared library: registered through GEOSPH_PLUGIN, named by a case's
// `plugins:` list, listed by `geosph models --plugin`, and governing a run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "apps/case/case_builder.hpp"
#include "apps/case/plugins.hpp"
#include "apps/case/run_case.hpp"
#include "core/config.hpp"

using namespace geosph;

namespace {

std::filesystem::path temp_dir(const std::string& tag) {
  auto d = std::filesystem::path(testing::TempDir()) /
           ("geosph_plugin_" + tag + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(d);
  return d;
}

// A clay column 0.5 m wide, 1 m high, free sides, on a fixed base, von Mises with strength s_u.
std::string clay_column(const std::string& plugin, double strength) {
  return "name: clay_column\n"
         "dimension: 2\n"
         "plugins: [" +
         plugin +
         "]\n"
         "particles: {dx: 0.05}\n"
         "kernel: {model: cubic_spline, h_over_dx: 1.3}\n"
         "gravity: [0, -9.81]\n"
         "time: {end: 0.6, cfl: 0.2}\n"
         "domain: {min: [-1.5, -0.3], max: [2.0, 1.4]}\n"
         "output: {frame_interval: 0.6, probe_interval: 0.01}\n"
         "phases:\n"
         "  - name: soil\n"
         "    model: soil\n"
         "    density: 2000\n"
         "    law: {model: von_mises, young_modulus: 5.0e6, poisson_ratio: 0.45, "
         "undrained_shear_strength: " +
         std::to_string(strength) +
         "}\n"
         "    viscosity: {alpha: 0.1, beta: 0}\n"
         "    damping: {coefficient: 0.02, until: 0.6}\n"
         "    initial_stress: {model: none}\n"
         "    blocks:\n"
         "      - {min: [0, 0], max: [0.5, 1.0]}\n"
         "walls:\n"
         "  - {name: base, holds: [soil], slip: no_slip, block: {min: [-1.2, -0.15], max: [1.7, "
         "0.0], normal: [0, 1]}}\n"
         "probes:\n"
         "  - {name: top, model: surface_height, layer: soil, at: [0.25], band: 0.1}\n"
         "  - {name: max_plastic_shear_strain, model: field_maximum, layer: soil, field: "
         "plastic_shear_strain}\n";
}

CaseOutcome run_text(const std::string& text, const std::string& tag) {
  const auto dir = temp_dir(tag);
  const auto file = dir / "case.yaml";
  std::ofstream(file) << text;
  CaseRequest rq;
  rq.file = file.string();
  rq.out_dir = (dir / "out").string();
  rq.quiet = true;
  rq.overwrite = true;  // the folder of an earlier test run
  return run_case(rq);
}

std::string check_error(const std::string& text, const std::string& name) {
  const auto dir = temp_dir("check");
  const auto file = dir / name;
  std::ofstream(file) << text;
  try {
    check_case(file.string(), {}, true);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// Checking a case loads none of its libraries unless asked: loading one runs its code.
TEST(Plugins, CheckLoadsNoLibraryUnlessAsked) {
  const auto dir = temp_dir("unasked");
  const auto file = dir / "clay.yaml";
  std::ofstream(file) << clay_column(VON_MISES_PLUGIN, 1e3);
  try {
    check_case(file.string(), {});
    ADD_FAILURE() << "a plugin was loaded unasked";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--load-plugins"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(check_case(file.string(), {}, true));
}

TEST(Plugins, RegistersALawThatIsNotBuiltIn) {
  EXPECT_FALSE(builtin_registries<2>().soil_models.contains("von_mises"));
  Registries<2> r = builtin_registries<2>();
  load_plugin<2>(VON_MISES_PLUGIN, r);
  ASSERT_TRUE(r.soil_models.contains("von_mises"));
  const auto& params = r.soil_models.entry("von_mises").params;
  ASSERT_EQ(params.size(), 3u);
  EXPECT_EQ(params[2].name, "undrained_shear_strength");
  const std::string listing = describe_models({VON_MISES_PLUGIN});
  EXPECT_NE(listing.find("von_mises"), std::string::npos);
  EXPECT_NE(listing.find("undrained_shear_strength [Pa], required"), std::string::npos);
  EXPECT_EQ(describe_models().find("von_mises"), std::string::npos);
  // Words print as words: a choice lists them.
  EXPECT_NE(listing.find("matching: one of mohr_coulomb_plane_strain | seed_paper, default "
                         "mohr_coulomb_plane_strain"),
            std::string::npos);
  EXPECT_NE(listing.find("eos: a table, required"), std::string::npos);
}

// The law from the library governs the run: a strong column stands, a weak one slumps.
// Free-standing vertical faces fail undrained once gamma H / s_u exceeds about 4 (Taylor).
TEST(Plugins, LawFromTheCaseGovernsTheRun) {
  const auto strong =
      run_text(clay_column(VON_MISES_PLUGIN, 50e3), "strong");             // gamma H / s_u = 0.39
  const auto weak = run_text(clay_column(VON_MISES_PLUGIN, 1e3), "weak");  // gamma H / s_u = 19.6
  EXPECT_NEAR(strong.results.at("top"), 1.0, 0.01);
  EXPECT_LT(weak.results.at("top"), 0.8);
  EXPECT_GT(weak.results.at("max_plastic_shear_strain"), 0.05);
}

// A bare file name is found next to the case file, not on the library search path.
TEST(Plugins, PathsAreRelativeToTheCaseFile) {
  const auto dir = temp_dir("relative");
  std::filesystem::copy_file(VON_MISES_PLUGIN, dir / "clay_law.so",
                             std::filesystem::copy_options::overwrite_existing);
  const auto file = dir / "case.yaml";
  std::ofstream(file) << clay_column("clay_law.so", 50e3);
  EXPECT_NO_THROW(check_case(file.string(), {}, true));
  // Also from the case's own folder: dlopen gets an absolute path, not the bare name.
  const auto cwd = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  EXPECT_NO_THROW(check_case("case.yaml", {}, true));
  std::filesystem::current_path(cwd);
  EXPECT_EQ(resolve_plugin_path("clay_law.so", file.string()),
            (dir / "clay_law.so").lexically_normal().string());
}

TEST(Plugins, BadPluginsAreNamedWithFileLineAndKey) {
  std::string text = clay_column("no_such_plugin.so", 1e3);
  std::string e = check_error(text, "missing.yaml");
  EXPECT_NE(e.find("missing.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("plugins"), std::string::npos) << e;
  EXPECT_NE(e.find("no such file"), std::string::npos) << e;
  EXPECT_NE(e.find("no_such_plugin.so"), std::string::npos) << e;
  e = check_error(clay_column(NOT_A_PLUGIN, 1e3), "not_plugin.yaml");
  EXPECT_NE(e.find("not a geosph plugin"), std::string::npos) << e;
  EXPECT_NE(e.find("geosph_register"), std::string::npos) << e;
  // Without the plugin the law is unknown, and the message says which laws there are.
  text = clay_column(VON_MISES_PLUGIN, 1e3);
  text.erase(text.find("plugins:"),
             text.find('\n', text.find("plugins:")) - text.find("plugins:") + 1);
  e = check_error(text, "no_plugin.yaml");
  EXPECT_NE(e.find("unknown soil model 'von_mises'"), std::string::npos) << e;
  // A wrong parameter of the plugin's law names the law and the key.
  text = clay_column(VON_MISES_PLUGIN, 1e3);
  text.replace(text.find("undrained_shear_strength"), 24, "undrained_strength");
  e = check_error(text, "bad_key.yaml");
  EXPECT_NE(e.find("undrained_strength"), std::string::npos) << e;
  EXPECT_NE(e.find("von_mises"), std::string::npos) << e;
}

// The command line lists a plugin's laws.
TEST(Plugins, ModelsCommandListsPluginLaws) {
  const std::string cmd = std::string(GEOSPH_BINARY) + " models --plugin " + VON_MISES_PLUGIN;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  ASSERT_TRUE(pipe);
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe.get())) out.append(buf, n);
  EXPECT_NE(out.find("von_mises"), std::string::npos);
}

// A seepage law from a plugin governs the coupling: the conductivity at every soil particle
// follows the plugin's law of the porosity.
TEST(Plugins, SeepageLawFromAPluginSetsTheConductivity) {
  const std::string text = std::string("name: lattice\nplugins: [") + POROSITY_POWER_LAW_PLUGIN +
                           "]\n"
                           "particles: {dx: 0.1}\n"
                           "time: {end: 0.1}\n"
                           "phases:\n"
                           "  - {name: water, model: water, eos: {model: tait, sound_speed: 20},\n"
                           "     blocks: [{min: [0, 0], max: [1, 1]}]}\n"
                           "  - {name: soil, model: soil, grain_density: 2650, porosity: 0.4,\n"
                           "     law: {model: linear_elastic, young_modulus: 1.0e7},\n"
                           "     blocks: [{min: [0, 0], max: [1, 1]}]}\n"
                           "couplings:\n"
                           "  - {model: seepage, between: [soil, water], law: {model: "
                           "porosity_power_law, reference_conductivity: 1.0e-3, "
                           "reference_porosity: 0.3, exponent: 4}}\n";
  const Config root = Config::load_string(text, "lattice.yaml");
  auto cs = build_case<2>(root, case_registries<2>(root, builtin_registries<2>()));
  cs->sim.initialize();
  const auto& S = cs->sim.world.layers[cs->sim.world.layer_index("soil")];
  const double expected = 1e-3 * std::pow(0.4 / 0.3, 4);
  for (double k : S.scalar("hydraulic_conductivity")) EXPECT_NEAR(k, expected, 1e-9 * expected);
  EXPECT_NE(describe_models({POROSITY_POWER_LAW_PLUGIN}).find("porosity_power_law"),
            std::string::npos);
}
