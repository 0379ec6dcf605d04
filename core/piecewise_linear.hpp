#pragma once

#include <array>
#include <utility>
#include <vector>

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

}  // namespace geosph
