// Reading back what a run wrote, for the restart and fault tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "apps/case/case_builder.hpp"
#include "core/run/io/checkpoint.hpp"

namespace geosph::testing_support {

// True in a build under AddressSanitizer (gcc or clang).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kUnderAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kUnderAddressSanitizer = true;
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A text's lines, without their line ends.
inline std::vector<std::string> lines_of(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A collection's text without the line naming the run that wrote it (a restart is a new run).
inline std::string without_run_id(std::string text) {
  const auto at = text.find("<!-- geosph run ");
  if (at != std::string::npos) text.erase(at, text.find('\n', at) + 1 - at);
  return text;
}

// The shipped sheet-pile case, the run the restart, fault and output tests interrupt.
inline const std::string sheet_pile =
    std::string(GEOSPH_SOURCE_DIR) + "/cases/sheet_pile/sheet_pile.yaml";

// The checkpoints in a run's folder, oldest first.
inline std::vector<std::filesystem::path> checkpoints_in(const std::filesystem::path& out) {
  std::vector<std::filesystem::path> all;
  for (const auto& e : std::filesystem::directory_iterator(out / "checkpoints"))
    if (e.path().extension() == ".h5") all.push_back(e.path());
  std::sort(all.begin(), all.end());
  return all;
}

// The world of a case filled from one of its checkpoints.
inline World<2> load_checkpoint(const std::filesystem::path& checkpoint, const std::string& file,
                                const std::vector<std::string>& overrides) {
  const Config root = Config::load_file(file, overrides);
  auto cs = build_case<2>(root, builtin_registries<2>());
  StateMap state;
  read_checkpoint<2>(checkpoint.string(), cs->sim.world, state);
  return std::move(cs->sim.world);
}

// Bit for bit: the clock, every particle's core fields and every named field.
inline void expect_same_state(const World<2>& a, const World<2>& b) {
  ASSERT_EQ(a.step, b.step);
  EXPECT_EQ(a.t, b.t);
  ASSERT_EQ(a.layers.size(), b.layers.size());
  for (std::size_t l = 0; l < a.layers.size(); ++l) {
    const auto &A = a.layers[l], &B = b.layers[l];
    ASSERT_EQ(A.size(), B.size()) << A.name();
    for (std::size_t i = 0; i < A.size(); ++i) {
      ASSERT_EQ(A.id[i], B.id[i]) << A.name() << " " << i;
      ASSERT_EQ(A.x[i], B.x[i]) << A.name() << " particle " << A.id[i];
      ASSERT_EQ(A.v[i], B.v[i]) << A.name() << " particle " << A.id[i];
      ASSERT_EQ(A.rho[i], B.rho[i]) << A.name() << " particle " << A.id[i];
      ASSERT_EQ(A.p[i], B.p[i]) << A.name() << " particle " << A.id[i];
    }
    // Every named field too: the soil's stress, its previous step, displacement, plastic strain.
    ASSERT_EQ(A.scalars().size(), B.scalars().size());
    for (const auto& [k, f] : A.scalars()) EXPECT_EQ(f, B.scalar(k)) << A.name() << " " << k;
    for (const auto& [k, f] : A.vectors()) EXPECT_EQ(f, B.vector(k)) << A.name() << " " << k;
    for (const auto& [k, f] : A.tensors()) EXPECT_EQ(f, B.tensor(k)) << A.name() << " " << k;
  }
}

}  // namespace geosph::testing_support
