#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "core/config.hpp"

namespace geosph {

// A value against one variable (a level against time, a head against height): piecewise linear
// through [x, y] points, constant beyond the ends.
class PiecewiseLinear {
 public:
  explicit PiecewiseLinear(std::vector<std::array<double, 2>> points)
      : points_(std::move(points)) {}
  double at(double t) const {
    if (t <= points_.front()[0]) return points_.front()[1];
    for (std::size_t k = 1; k < points_.size(); ++k)
      if (t < points_[k][0]) {
        const auto &a = points_[k - 1], &b = points_[k];
        return a[1] + (t - a[0]) / (b[0] - a[0]) * (b[1] - a[1]);
      }
    return points_.back()[1];
  }
  const std::vector<std::array<double, 2>>& points() const { return points_; }

 private:
  std::vector<std::array<double, 2>> points_;
};

// The key `key` of `c` as a constant (a number) or a table [[variable, value], ...] with the
// variable increasing from point to point; errors name the key.
inline PiecewiseLinear piecewise_linear(const Config& c, const std::string& key,
                                        const std::string& variable) {
  if (!c.node()[key].IsSequence())
    return PiecewiseLinear(std::vector<std::array<double, 2>>{{0.0, c.number(key)}});
  std::vector<std::array<double, 2>> points;
  for (const auto& row : c.table(key, 2)) points.push_back({row[0], row[1]});
  if (points.empty()) c.fail(key, "needs at least one [" + variable + ", " + key + "] point");
  for (std::size_t k = 1; k < points.size(); ++k)
    if (!(points[k][0] > points[k - 1][0]))
      c.fail(key, variable + "s must increase from point to point");
  return PiecewiseLinear(std::move(points));
}

}  // namespace geosph
