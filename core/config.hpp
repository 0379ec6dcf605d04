// YAML case loading with validation: every error names the file, line, column and dotted key and
// says what was expected; keys nobody read are errors with a 'did you mean'.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/registry.hpp"
#include "core/vec.hpp"

namespace geosph {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ConfigOrigin {
  std::string file;
  std::set<std::string> overridden;  // dotted paths set from the command line
};

// Inclusive / exclusive numeric bounds for validation.
struct Range {
  double min = -1e308, max = 1e308;
  bool min_open = false, max_open = false;
  static Range positive() { return {0.0, 1e308, true, false}; }
  static Range non_negative() { return {0.0, 1e308, false, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range half_open(double a, double b) { return {a, b, false, true}; }
  static Range open(double a, double b) { return {a, b, true, true}; }
  bool contains(double v) const;
  std::string describe() const;
};

class Config {
 public:
  Config(YAML::Node node, std::string path, std::shared_ptr<const ConfigOrigin> origin);

  // Loads a file and applies `KEY=VALUE` overrides (dotted paths, list items by index).
  static Config load_file(const std::string& file, const std::vector<std::string>& overrides = {});
  static Config load_string(const std::string& text, const std::string& name = "<string>",
                            const std::vector<std::string>& overrides = {});

  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  bool has(const std::string& key) const;

  double number(const std::string& key, Range range = {}) const;
  double number(const std::string& key, double fallback, Range range = {}) const;
  int integer(const std::string& key, int fallback, Range range = {}) const;
  int integer(const std::string& key, Range range = {}) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed) const;
  std::vector<double> numbers(const std::string& key, std::size_t count) const;
  template <int D>
  Vec<D> vec(const std::string& key) const {
    const auto v = numbers(key, D);
    Vec<D> out;
    for (int d = 0; d < D; ++d) out[d] = v[static_cast<std::size_t>(d)];
    return out;
  }
  template <int D>
  Vec<D> vec(const std::string& key, const Vec<D>& fallback) const {
    return has(key) ? vec<D>(key) : fallback;
  }

  // A list of words, e.g. [level_left, level_right] or [top].
  std::vector<std::string> words(const std::string& key) const;
  // A list of rows of numbers, each `width` long (reference tables).
  std::vector<std::vector<double>> table(const std::string& key, std::size_t width) const;

  Config child(const std::string& key) const;              // a mapping, required
  Config child_or_empty(const std::string& key) const;     // a mapping, or {} when absent
  std::vector<Config> list(const std::string& key) const;  // a sequence of mappings
  std::vector<std::string> keys() const;

  // Errors for every key of this mapping that nobody read.
  void done() const;
  // Reads registry parameters (ParamSpec) from this mapping, defaults filled in.
  std::map<std::string, double> params(const std::vector<ParamSpec>& specs,
                                       const std::string& skip_key = "model") const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  [[noreturn]] void fail_here(const std::string& what) const;
  std::string where(const std::string& key) const;
  std::string dotted(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  const std::string& file() const { return origin_->file; }

 private:
  YAML::Node get(const std::string& key) const;
  void mark_used(const std::string& key) const { used_->insert(key); }
  std::string locate(const YAML::Mark& m, const std::string& dotted_key) const;

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const ConfigOrigin> origin_;
  std::shared_ptr<std::set<std::string>> used_;
  std::shared_ptr<std::map<std::string, std::string>> resolved_;
  void record(const std::string& key, const std::string& value, bool is_default) const;

 public:
  // Every value read so far, defaults included, by dotted key: the resolved case.
  const std::map<std::string, std::string>& resolved() const { return *resolved_; }
};

}  // namespace geosph
