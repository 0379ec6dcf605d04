// 'Did you mean' suggestions for misspelt keys and model names.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

namespace geosph {

inline std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// The closest candidate within a third of the word's length, or "" when nothing is close.
inline std::string closest_match(const std::string& word, const std::vector<std::string>& options) {
  std::string best;
  std::size_t best_d = word.size() / 3 + 2;
  for (const auto& o : options) {
    const std::size_t d = edit_distance(word, o);
    if (d < best_d) {
      best_d = d;
      best = o;
    }
  }
  return best;
}

// " (did you mean 'x'?)" for the closest candidate, or "" when nothing is close.
inline std::string did_you_mean(const std::string& word, const std::vector<std::string>& options) {
  const std::string near = closest_match(word, options);
  return near.empty() ? std::string() : " (did you mean '" + near + "'?)";
}

}  // namespace geosph
