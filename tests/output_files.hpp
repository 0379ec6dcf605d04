// Reading back what a run wrote, for the restart and fault tests.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace geosph::testing_support {

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A collection's text without the line naming the run that wrote it (a restart is a new run).
inline std::string without_run_id(std::string text) {
  const auto at = text.find("<!-- geosph run ");
  if (at != std::string::npos) text.erase(at, text.find('\n', at) + 1 - at);
  return text;
}

// The checkpoints in a run's folder, oldest first.
inline std::vector<std::filesystem::path> checkpoints_in(const std::filesystem::path& out) {
  std::vector<std::filesystem::path> all;
  for (const auto& e : std::filesystem::directory_iterator(out / "checkpoints"))
    if (e.path().extension() == ".h5") all.push_back(e.path());
  std::sort(all.begin(), all.end());
  return all;
}

}  // namespace geosph::testing_support
