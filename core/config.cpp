#include "core/config.hpp"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "core/suggest.hpp"

namespace geosph {

namespace {
std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
std::string scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}
}  // namespace

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  if (min_open ? v <= min : v < min) return false;
  if (max_open ? v >= max : v > max) return false;
  return true;
}

std::string Range::describe() const {
  const bool lo = min > -1e307, hi = max < 1e307;
  if (lo && hi)
    return "in " + std::string(min_open ? "(" : "[") + fmt(min) + ", " + fmt(max) +
           (max_open ? ")" : "]");
  if (lo) return std::string(min_open ? "> " : ">= ") + fmt(min);
  if (hi) return std::string(max_open ? "< " : "<= ") + fmt(max);
  return "a number";
}

Config::Config(YAML::Node node, std::string path, std::shared_ptr<const ConfigOrigin> origin)
    : node_(std::move(node)),
      path_(std::move(path)),
      origin_(std::move(origin)),
      used_(std::make_shared<std::set<std::string>>()),
      resolved_(std::make_shared<std::map<std::string, std::string>>()) {}

void Config::record(const std::string& key, const std::string& value, bool is_default) const {
  (*resolved_)[dotted(key)] = is_default ? value + "  # default" : value;
}

namespace {
// A list item of a --set path: by index (walls.1) or by the item's name, or its model where it
// has no name (phases.soil, couplings.seepage).
std::size_t list_item(const YAML::Node& list, const std::string& part, const std::string& ov) {
  const bool digits = !part.empty() && std::all_of(part.begin(), part.end(), [](unsigned char c) {
    return std::isdigit(c) != 0;
  });
  if (digits) {
    const std::size_t idx = std::stoul(part);
    if (idx >= list.size()) throw ConfigError("--set " + ov + ": list index out of range");
    return idx;
  }
  std::string names;
  for (std::size_t k = 0; k < list.size(); ++k) {
    const YAML::Node item = list[k];
    if (!item.IsMap()) continue;
    const YAML::Node key = item["name"] ? item["name"] : item["model"];
    if (!key || !key.IsScalar()) continue;
    if (key.Scalar() == part) return k;
    names += (names.empty() ? "" : ", ") + key.Scalar();
  }
  throw ConfigError("--set " + ov + ": no list item is named '" + part +
                    "' (give an index or one of: " + (names.empty() ? "none" : names) + ")");
}
}  // namespace

namespace {
// "file:line:column" of a mark.
std::string at(const std::string& name, const YAML::Mark& m) {
  return name + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}
// Where a second document starts, if the text has one. Events only, and at most two documents:
// yaml-cpp's LoadAll never ends on some malformed texts (its parser keeps finding documents).
struct DocumentStarts final : YAML::EventHandler {
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& m) override { starts.push_back(m); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};
std::optional<YAML::Mark> second_document(const std::string& text) {
  // A second document needs a marker line ('---' or '...') at the start of a line: without one,
  // no second parse.
  bool marker = false;
  for (std::size_t at = 0; at < text.size() && !marker; ++at) {
    if (at > 0 && text[at - 1] != '\n') continue;
    marker = text.compare(at, 3, "---") == 0 || text.compare(at, 3, "...") == 0;
  }
  if (!marker) return {};
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts events;
  if (!parser.HandleNextDocument(events) || !parser.HandleNextDocument(events)) return {};
  return events.starts.size() > 1 ? events.starts[1] : YAML::Mark{};
}

// YAML takes the first of two equal keys without a word; a case that gives one twice is an error.
void refuse_duplicate_keys(const YAML::Node& n, const std::string& name, const std::string& path) {
  if (n.IsSequence()) {
    for (std::size_t k = 0; k < n.size(); ++k)
      refuse_duplicate_keys(n[k], name, path + (path.empty() ? "" : ".") + std::to_string(k));
  } else if (n.IsMap()) {
    std::map<std::string, YAML::Mark> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : "";
      const std::string dotted = path + (path.empty() ? "" : ".") + key;
      const auto [first, fresh] = seen.emplace(key, it->first.Mark());
      if (!fresh)
        throw ConfigError(at(name, it->first.Mark()) + ": key '" + dotted +
                          "' is given twice (first at line " +
                          std::to_string(first->second.line + 1) + ")");
      refuse_duplicate_keys(it->second, name, dotted);
    }
  }
}
}  // namespace

Config Config::load_string(const std::string& text, const std::string& name,
                           const std::vector<std::string>& overrides) {
  auto origin = std::make_shared<ConfigOrigin>();
  origin->file = name;
  YAML::Node root;
  try {
    root = YAML::Load(text);
    if (const auto second = second_document(text))
      throw ConfigError(at(name, *second) +
                        ": a second YAML document (after '---'): a case file holds one case");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(at(name, e.mark) + ": YAML syntax error: " + e.msg);
  }
  refuse_duplicate_keys(root, name, "");
  if (!root.IsMap())
    throw ConfigError(name + ":1:1: a case file must be a mapping of keys (name:, water:, ...)");
  Config c(root, "", origin);
  if (overrides.empty()) return c;
  auto with = std::make_shared<ConfigOrigin>(*origin);
  for (const std::string& ov : overrides) {
    const auto eq = ov.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError("--set " + ov + ": expected KEY=VALUE, e.g. particles.dx=0.005");
    const std::string key = ov.substr(0, eq), value = ov.substr(eq + 1);
    YAML::Node parsed;
    try {
      parsed = YAML::Load(value);
    } catch (const YAML::Exception& e) {
      throw ConfigError("--set " + ov + ": value is not valid YAML: " + e.msg);
    }
    // Walk the dotted path, creating mappings as needed; numeric parts index lists.
    std::vector<std::string> parts;
    std::stringstream ks(key);
    for (std::string part; std::getline(ks, part, '.');) parts.push_back(part);
    std::vector<YAML::Node> chain{c.node_};
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
      YAML::Node cur = chain.back();
      YAML::Node next;
      if (cur.IsSequence()) {
        next = cur[list_item(cur, parts[k], ov)];
      } else {
        if (!cur.IsMap() && !cur.IsNull())
          throw ConfigError("--set " + ov + ": '" + parts[k] +
                            "' is a value, not a mapping of keys");
        next = cur[parts[k]];
        if (!next.IsDefined() || next.IsNull()) {
          cur[parts[k]] = YAML::Node(YAML::NodeType::Map);
          next = cur[parts[k]];
        }
      }
      chain.push_back(next);
    }
    YAML::Node last = chain.back();
    if (last.IsSequence()) {
      last[list_item(last, parts.back(), ov)] = parsed;
    } else if (last.IsMap() || last.IsNull()) {
      last[parts.back()] = parsed;
    } else {
      throw ConfigError("--set " + ov + ": '" + key +
                        "' goes inside a value that is not a mapping");
    }
    with->overridden.insert(key);
  }
  return Config(c.node_, "", with);
}

Config Config::load_file(const std::string& file, const std::vector<std::string>& overrides) {
  // Not a device, a FIFO or a folder: reading one would block or never end.
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto status = fs::status(file, ec);
  if (ec || !fs::exists(status)) throw ConfigError(file + ": cannot open the case file");
  if (!fs::is_regular_file(status))
    throw ConfigError(file + ": the case is not a regular file (a device, FIFO or folder)");
  constexpr std::uintmax_t largest = 16u << 20;
  if (fs::file_size(file, ec) > largest)
    throw ConfigError(file + ": the case file is larger than 16 MiB; a case is a page of YAML");
  std::ifstream in(file);
  if (!in) throw ConfigError(file + ": cannot open the case file");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_string(ss.str(), file, overrides);
}

std::string Config::locate(const YAML::Mark& m, const std::string& dotted_key) const {
  if (origin_->overridden.count(dotted_key)) return "--set " + dotted_key;
  if (m.line < 0) return origin_->file;
  return at(origin_->file, m);
}

std::string Config::where(const std::string& key) const {
  YAML::Node n = get(key);
  const YAML::Mark m = n.IsDefined() ? n.Mark() : node_.Mark();
  return locate(m, dotted(key));
}

void Config::fail(const std::string& key, const std::string& what) const {
  if (!has(key) && node_.IsMap()) {
    // A required key that is absent is most often a misspelt one: name that one instead.
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (k != key && !used_->count(k) && closest_match(k, {key}) == key)
        throw ConfigError(locate(it->first.Mark(), dotted(k)) + ": unknown key '" + dotted(k) +
                          "' (did you mean '" + dotted(key) + "'?)");
    }
  }
  throw ConfigError(where(key) + ": key '" + dotted(key) + "': " + what);
}

void Config::fail_here(const std::string& what) const {
  throw ConfigError(locate(node_.Mark(), path_) + ": " +
                    (path_.empty() ? std::string() : "key '" + path_ + "': ") + what);
}

YAML::Node Config::get(const std::string& key) const {
  if (!node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (it->first.Scalar() == key) return it->second;
  return YAML::Node(YAML::NodeType::Undefined);
}

bool Config::has(const std::string& key) const {
  YAML::Node n = get(key);
  return n.IsDefined() && !n.IsNull();
}

double Config::number(const std::string& key, Range range) const {
  mark_used(key);
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull())
    fail(key, "is required (expected a number " + range.describe() + ")");
  if (!n.IsScalar()) fail(key, "expected a number, got " + scalar_text(n));
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a number, got " + scalar_text(n));
  }
  if (!std::isfinite(v)) fail(key, "expected a finite number, got " + scalar_text(n));
  if (!range.contains(v)) fail(key, "expected a number " + range.describe() + ", got " + fmt(v));
  record(key, n.Scalar(), false);
  return v;
}

double Config::number(const std::string& key, double fallback, Range range) const {
  mark_used(key);
  if (has(key)) return number(key, range);
  record(key, fmt(fallback), true);
  return fallback;
}

int Config::integer(const std::string& key, Range range) const {
  const double v = number(key, range);
  if (std::floor(v) != v || std::fabs(v) > 2e9) fail(key, "expected a whole number, got " + fmt(v));
  return static_cast<int>(v);
}

int Config::integer(const std::string& key, int fallback, Range range) const {
  mark_used(key);
  if (has(key)) return integer(key, range);
  record(key, std::to_string(fallback), true);
  return fallback;
}

bool Config::boolean(const std::string& key, bool fallback) const {
  mark_used(key);
  if (!has(key)) {
    record(key, fallback ? "true" : "false", true);
    return fallback;
  }
  YAML::Node n = get(key);
  try {
    if (n.IsScalar()) {
      const bool b = n.as<bool>();
      record(key, b ? "true" : "false", false);
      return b;
    }
  } catch (const YAML::Exception&) {
  }
  fail(key, "expected true or false, got " + scalar_text(n));
}

std::string Config::string(const std::string& key) const {
  mark_used(key);
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) fail(key, "is required (expected a word)");
  if (!n.IsScalar()) fail(key, "expected a word, got " + scalar_text(n));
  record(key, n.Scalar(), false);
  return n.Scalar();
}

std::string Config::string(const std::string& key, const std::string& fallback) const {
  mark_used(key);
  if (has(key)) return string(key);
  record(key, fallback, true);
  return fallback;
}

std::string Config::choice(const std::string& key, const std::string& fallback,
                           const std::vector<std::string>& allowed) const {
  const std::string v = string(key, fallback);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "'" + v + "' is not one of: " + list + did_you_mean(v, allowed));
}

// count 0: a list of any length but empty.
std::vector<double> Config::numbers(const std::string& key, std::size_t count) const {
  mark_used(key);
  YAML::Node n = get(key);
  const std::string expected = count > 0 ? std::to_string(count) + " numbers" : "numbers";
  if (!n.IsDefined() || n.IsNull()) fail(key, "is required (expected a list of " + expected + ")");
  if (!n.IsSequence() || (count > 0 ? n.size() != count : n.size() == 0))
    fail(key, "expected a list of " + expected + ", got " +
                  (n.IsSequence() ? "a list of " + std::to_string(n.size()) : scalar_text(n)));
  std::vector<double> out;
  for (std::size_t k = 0; k < n.size(); ++k) {
    try {
      out.push_back(n[k].as<double>());
    } catch (const YAML::Exception&) {
      throw ConfigError(locate(n[k].Mark(), dotted(key)) + ": key '" + dotted(key) + "': item " +
                        std::to_string(k) + " is not a number (" + scalar_text(n[k]) + ")");
    }
    if (!std::isfinite(out.back())) fail(key, "items must be finite numbers");
  }
  std::string text = "[";
  for (std::size_t k = 0; k < out.size(); ++k) text += (k ? ", " : "") + fmt(out[k]);
  record(key, text + "]", false);
  return out;
}

std::vector<std::string> Config::words(const std::string& key) const {
  mark_used(key);
  YAML::Node n = get(key);
  std::vector<std::string> out;
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsSequence()) fail(key, "expected a list of words, got " + scalar_text(n));
  std::string text = "[";
  for (std::size_t k = 0; k < n.size(); ++k) {
    if (!n[k].IsScalar())
      throw ConfigError(locate(n[k].Mark(), dotted(key)) + ": key '" + dotted(key) + "': item " +
                        std::to_string(k) + " is not a word");
    out.push_back(n[k].Scalar());
    text += (k ? ", " : "") + out.back();
  }
  record(key, text + "]", false);
  return out;
}

std::vector<std::vector<double>> Config::table(const std::string& key, std::size_t width) const {
  mark_used(key);
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) fail(key, "is required (expected a list of rows)");
  if (!n.IsSequence() || n.size() == 0) fail(key, "expected a list of rows, got " + scalar_text(n));
  std::vector<std::vector<double>> out;
  for (std::size_t k = 0; k < n.size(); ++k) {
    const YAML::Node row = n[k];
    const std::string at =
        locate(row.Mark(), dotted(key)) + ": key '" + dotted(key) + "': row " + std::to_string(k);
    if (!row.IsSequence() || row.size() != width)
      throw ConfigError(at + ": expected " + std::to_string(width) + " numbers");
    std::vector<double> r;
    for (std::size_t c = 0; c < width; ++c) {
      try {
        r.push_back(row[c].as<double>());
      } catch (const YAML::Exception&) {
        throw ConfigError(at + ": item " + std::to_string(c) + " is not a number");
      }
    }
    out.push_back(r);
  }
  record(key, "<table of " + std::to_string(out.size()) + " rows>", false);
  return out;
}

Config Config::child(const std::string& key) const {
  mark_used(key);
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) fail(key, "is required (expected a mapping of keys)");
  if (!n.IsMap()) fail(key, "expected a mapping of keys, got " + scalar_text(n));
  Config c(n, dotted(key), origin_);
  c.resolved_ = resolved_;
  return c;
}

Config Config::child_or_empty(const std::string& key) const {
  mark_used(key);
  if (!has(key)) {
    Config c(YAML::Node(YAML::NodeType::Map), dotted(key), origin_);
    c.resolved_ = resolved_;
    return c;
  }
  return child(key);
}

std::vector<Config> Config::list(const std::string& key) const {
  mark_used(key);
  std::vector<Config> out;
  YAML::Node n = get(key);
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsSequence()) fail(key, "expected a list, got " + scalar_text(n));
  for (std::size_t k = 0; k < n.size(); ++k) {
    const std::string p = dotted(key) + "." + std::to_string(k);
    if (!n[k].IsMap())
      throw ConfigError(locate(n[k].Mark(), p) + ": key '" + p + "': expected a mapping, got " +
                        scalar_text(n[k]));
    out.emplace_back(n[k], p, origin_);
    out.back().resolved_ = resolved_;
  }
  return out;
}

std::vector<std::string> Config::keys() const {
  std::vector<std::string> k;
  if (node_.IsMap())
    for (auto it = node_.begin(); it != node_.end(); ++it) k.push_back(it->first.Scalar());
  return k;
}

void Config::done() const {
  std::vector<std::string> known(used_->begin(), used_->end());
  if (!node_.IsMap()) return;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (used_->count(k)) continue;
    const std::string near = closest_match(k, known);
    throw ConfigError(locate(it->first.Mark(), dotted(k)) + ": unknown key '" + dotted(k) + "'" +
                      (near.empty() ? std::string() : " (did you mean '" + dotted(near) + "'?)"));
  }
}

std::map<std::string, double> Config::params(const std::vector<ParamSpec>& specs,
                                             const std::string& skip_key) const {
  std::map<std::string, double> out;
  if (!skip_key.empty()) mark_used(skip_key);
  for (const auto& s : specs) {
    if (s.kind != ParamSpec::Kind::number) continue;  // the factory reads the typed kinds
    Range r{s.min, s.max, s.min_exclusive, false};
    if (s.required())
      out[s.name] = number(s.name, r);
    else
      out[s.name] = number(s.name, s.default_value, r);
  }
  done();
  return out;
}

}  // namespace geosph
