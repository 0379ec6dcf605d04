// Runs a shipped case (cases/REL) quietly into a temporary folder of its own, for the
// verification tests.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "apps/case/case_builder.hpp"
#include "apps/case/run_case.hpp"

namespace geosph::testing_support {

inline CaseOutcome run_shipped_case(const std::string& rel, std::vector<std::string> overrides,
                                    const std::string& tag) {
  CaseRequest rq;
  rq.file = std::string(GEOSPH_SOURCE_DIR) + "/cases/" + rel;
  rq.overrides = std::move(overrides);
  rq.out_dir = (std::filesystem::path(testing::TempDir()) /
                ("geosph_" + tag + "_" + std::to_string(getpid())))
                   .string();
  rq.quiet = true;
  rq.overwrite = true;  // the folder of an earlier test run
  return run_case(rq);
}

// A case from the text of its file (named `file` in messages), built and initialised.
inline std::unique_ptr<Case<2>> build_from_text(const std::string& text, const std::string& file) {
  auto cs = build_case<2>(Config::load_string(text, file), builtin_registries<2>());
  cs->sim.initialize();
  return cs;
}

// The message of the ConfigError that `read` throws on the case file loaded with the
// overrides, or "no error".
template <class Read>
std::string config_error(const std::string& file, const std::vector<std::string>& overrides,
                         Read read) {
  try {
    read(Config::load_file(file, overrides));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

inline double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

}  // namespace geosph::testing_support
