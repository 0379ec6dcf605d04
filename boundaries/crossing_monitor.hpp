// Counts fluid particles whose step crosses a thin wall's centre line: a wall that leaks is a
// defect to report, not a state to hide.
#pragma once

#include <atomic>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/world.hpp"

namespace geosph {

class CrossingMonitor final : public Component<2> {
 public:
  CrossingMonitor(std::string wall, std::size_t fluid_layer,
                  std::vector<std::pair<Vec<2>, Vec<2>>> segments)
      : wall_(std::move(wall)), fluid_(fluid_layer), segments_(std::move(segments)) {}

  std::string name() const override { return wall_ + " crossing monitor"; }
  long crossings() const { return crossings_; }
  const std::string& wall() const { return wall_; }

  void before_step(World<2>& w) override {
    auto& L = w.layers[fluid_];
    L.add_vector("x_before_step");
    auto& prev = L.vector("x_before_step");
    std::copy(L.x.begin(), L.x.end(), prev.begin());
  }

  void after_step(World<2>& w) override {
    const auto& L = w.layers[fluid_];
    const auto& prev = L.vector("x_before_step");
    long count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
    for (std::size_t i = 0; i < L.owned(); ++i)
      for (const auto& [a, b] : segments_)
        if (segments_cross(prev[i], L.x[i], a, b)) {
          ++count;
          break;
        }
    crossings_ += static_cast<long>(w.sum_over_ranks(static_cast<double>(count)));  // every rank's
  }

  void save_state(StateMap& s) const override {
    s["crossings." + wall_] = {static_cast<double>(crossings_)};
  }
  void load_state(const StateMap& s) override {
    const auto it = s.find("crossings." + wall_);
    if (it != s.end() && !it->second.empty()) crossings_ = static_cast<long>(it->second[0]);
  }

  static bool segments_cross(const Vec<2>& p, const Vec<2>& q, const Vec<2>& a, const Vec<2>& b) {
    auto cross = [](const Vec<2>& u, const Vec<2>& v) { return u[0] * v[1] - u[1] * v[0]; };
    const double d1 = cross(b - a, p - a), d2 = cross(b - a, q - a);
    const double d3 = cross(q - p, a - p), d4 = cross(q - p, b - p);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0.0 && d2 != 0.0;
  }

 private:
  std::string wall_;
  std::size_t fluid_;
  std::vector<std::pair<Vec<2>, Vec<2>>> segments_;
  long crossings_ = 0;
};

}  // namespace geosph
