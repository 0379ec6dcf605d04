// A small JSON writer for summary.json: flat keys to numbers, strings or nested objects.
#pragma once

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

namespace geosph {

class JsonObject {
 public:
  void set(const std::string& key, double v) { items_[key] = Item{v}; }
  void set(const std::string& key, const std::string& v) { items_[key] = Item{v}; }
  // Kept whole and laid out at its depth when written.
  void set(const std::string& key, const JsonObject& v) {
    items_[key] = Item{std::make_shared<const JsonObject>(v)};
  }
  void set_list(const std::string& key, const std::vector<double>& v) {
    std::ostringstream os;
    os << "[";
    for (std::size_t k = 0; k < v.size(); ++k) os << (k ? ", " : "") << number(v[k]);
    os << "]";
    items_[key] = Item{Nested{os.str()}};
  }

  std::string str(int indent = 0) const {
    std::ostringstream os;
    const std::string pad(2 * (indent + 1), ' '), end_pad(2 * indent, ' ');
    os << "{\n";
    std::size_t k = 0;
    for (const auto& [key, item] : items_) {
      os << pad << quote(key) << ": ";
      if (auto d = std::get_if<double>(&item.value)) os << number(*d);
      if (auto s = std::get_if<std::string>(&item.value)) os << quote(*s);
      if (auto n = std::get_if<Nested>(&item.value)) os << n->text;
      if (auto o = std::get_if<std::shared_ptr<const JsonObject>>(&item.value))
        os << (*o)->str(indent + 1);
      os << (++k < items_.size() ? ",\n" : "\n");
    }
    os << end_pad << "}";
    return os.str();
  }

  static std::string number(double v) {
    if (!std::isfinite(v)) return "null";
    std::ostringstream os;
    os << std::setprecision(10) << v;
    return os.str();
  }
  static std::string quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') out += '\\';
      if (c == '\n') {
        out += "\\n";
        continue;
      }
      if (static_cast<unsigned char>(c) < 0x20) {  // other control characters: \u00XX
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
        out += buf;
        continue;
      }
      out += c;
    }
    return out + "\"";
  }

 private:
  struct Nested {
    std::string text;
  };
  struct Item {
    std::variant<double, std::string, Nested, std::shared_ptr<const JsonObject>> value;
  };
  std::map<std::string, Item> items_;
};

}  // namespace geosph
