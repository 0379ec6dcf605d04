// String-keyed factories with a description of each entry's parameters, one registry per family.
#pragma once

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/suggest.hpp"

namespace geosph {

// One parameter of a registered model: what `geosph models` prints and the loader validates.
// A number (the constructor: a unit, a default or NaN for required, a range), or one of the
// typed kinds made by the named constructors: a choice of words, a name, a vector, a table.
struct ParamSpec {
  enum class Kind { number, choice, word, words, vector, table };

  ParamSpec(std::string name_, std::string unit_,
            double default_value_ = std::numeric_limits<double>::quiet_NaN(),
            double min_ = -std::numeric_limits<double>::infinity(),
            double max_ = std::numeric_limits<double>::infinity(), std::string description_ = {},
            bool min_exclusive_ = false, std::string default_text_ = {})
      : name(std::move(name_)),
        unit(std::move(unit_)),
        default_value(default_value_),
        min(min_),
        max(max_),
        description(std::move(description_)),
        min_exclusive(min_exclusive_),
        default_text(std::move(default_text_)) {}

  // One word of `words`; `default_word` empty: required.
  static ParamSpec choice(std::string name, std::vector<std::string> words,
                          std::string default_word, std::string description) {
    ParamSpec p(std::move(name), "-", 0.0, 0.0, 0.0, std::move(description), false,
                std::move(default_word));
    p.kind = Kind::choice;
    p.choices = std::move(words);
    return p;
  }
  // A name (a layer, a field); `default_text` empty: required.
  static ParamSpec word(std::string name, std::string description, std::string default_text = {}) {
    ParamSpec p(std::move(name), "-", 0.0, 0.0, 0.0, std::move(description), false,
                std::move(default_text));
    p.kind = Kind::word;
    return p;
  }
  // A list of names (layers); `default_text` empty: required.
  static ParamSpec words(std::string name, std::string description, std::string default_text = {}) {
    ParamSpec p = word(std::move(name), std::move(description), std::move(default_text));
    p.kind = Kind::words;
    return p;
  }
  // `count` numbers ("D", "D-1", "2", ...) in `unit`; `default_text` empty: required.
  static ParamSpec vector(std::string name, std::string unit, std::string count,
                          std::string description, std::string default_text = {}) {
    ParamSpec p(std::move(name), std::move(unit), 0.0, 0.0, 0.0, std::move(description), false,
                std::move(default_text));
    p.kind = Kind::vector;
    p.count = std::move(count);
    return p;
  }
  // A block of keys (`{model: ..., ...}`) or a list of them; `default_text` empty: required.
  static ParamSpec table(std::string name, std::string description, std::string default_text = {}) {
    ParamSpec p(std::move(name), "-", 0.0, 0.0, 0.0, std::move(description), false,
                std::move(default_text));
    p.kind = Kind::table;
    return p;
  }

  std::string name;
  std::string unit;
  double default_value;  // a number's; NaN: required
  double min, max;
  std::string description;
  bool min_exclusive;
  std::string default_text;  // a number's default that is not fixed ("dx"); the typed kinds'
  Kind kind = Kind::number;
  std::vector<std::string> choices;  // a choice's words
  std::string count;                 // a vector's length
  bool required() const {
    if (kind == Kind::number) return default_value != default_value && default_text.empty();
    return default_text.empty();
  }
};

class UnknownKeyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <class Product, class... Args>
class Registry {
 public:
  using Factory = std::function<Product(Args...)>;
  struct Entry {
    Factory make;
    std::vector<ParamSpec> params;
    std::string description;
  };

  explicit Registry(std::string family) : family_(std::move(family)) {}

  void add(const std::string& key, Factory make, std::vector<ParamSpec> params = {},
           std::string description = {}) {
    if (entries_.count(key)) throw std::logic_error(family_ + " '" + key + "' registered twice");
    entries_.emplace(key, Entry{std::move(make), std::move(params), std::move(description)});
  }

  bool contains(const std::string& key) const { return entries_.count(key) > 0; }

  const Entry& entry(const std::string& key) const {
    auto it = entries_.find(key);
    if (it == entries_.end()) throw UnknownKeyError(unknown_message(key));
    return it->second;
  }

  Product create(const std::string& key, Args... args) const {
    return entry(key).make(std::forward<Args>(args)...);
  }

  std::vector<std::string> keys() const {
    std::vector<std::string> k;
    for (const auto& [name, e] : entries_) k.push_back(name);
    return k;
  }
  const std::string& family() const { return family_; }
  const std::map<std::string, Entry>& entries() const { return entries_; }

  std::string unknown_message(const std::string& key) const {
    std::string msg =
        "unknown " + family_ + " '" + key + "'" + did_you_mean(key, keys()) + "; valid: ";
    bool first = true;
    for (const auto& k : keys()) {
      msg += (first ? "" : ", ") + k;
      first = false;
    }
    return msg;
  }

 private:
  std::string family_;
  std::map<std::string, Entry> entries_;
};

}  // namespace geosph
