// Fixed-size linear algebra used everywhere: Vec<D> for positions, Mat3 for stress and strain.
#pragma once

#include <Eigen/Core>

namespace geosph {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

// Stress and strain stay 3x3 in 2D too: plane strain keeps sigma_zz.
using Mat3 = Eigen::Matrix3d;

template <int D>
inline Vec<D> zero_vec() {
  return Vec<D>::Zero();
}

}  // namespace geosph
