// Fixed-size linear algebra used everywhere: Vec<D> for positions, Mat3 for stress and strain.
#pragma once

#include <Eigen/Core>

namespace geosph {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

// Stress and strain stay 3x3 in 2D too: plane strain keeps sigma_zz.
using Mat3 = Eigen::Matrix3d;

// Whether a point lies in the closed box [lo, hi].
template <int D>
bool inside_box(const Vec<D>& x, const Vec<D>& lo, const Vec<D>& hi) {
  return !((x.array() < lo.array()).any() || (x.array() > hi.array()).any());
}

template <int D>
inline Vec<D> zero_vec() {
  return Vec<D>::Zero();
}

}  // namespace geosph
