// Kernel normalisation and gradient consistency (REFERENCES.md section 1).
#include <gtest/gtest.h>

#include <cmath>

#include "core/kernel.hpp"

using namespace geosph;

namespace {
// Sum of f over a lattice of spacing dx around the origin, in D dimensions.
template <int D, class F>
double lattice_sum(double dx, int n, F f) {
  double s = 0.0;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = (D == 3 ? -n : 0); k <= (D == 3 ? n : 0); ++k) {
        Vec<D> x;
        x[0] = i * dx;
        x[1] = j * dx;
        if constexpr (D == 3) x[2] = k * dx;
        s += f(x) * std::pow(dx, D);
      }
  return s;
}
}  // namespace

TEST(Kernel, CubicSpline2DIntegratesToOne) {
  CubicSpline<2> k(1.0);
  EXPECT_NEAR(lattice_sum<2>(0.01, 220, [&](const Vec<2>& x) { return k.w(x.norm()); }), 1.0, 1e-4);
}

TEST(Kernel, CubicSpline3DIntegratesToOne) {
  CubicSpline<3> k(1.0);
  EXPECT_NEAR(lattice_sum<3>(0.04, 55, [&](const Vec<3>& x) { return k.w(x.norm()); }), 1.0, 1e-3);
}

TEST(Kernel, WendlandIntegratesToOneIn2DAnd3D) {
  WendlandC2<2> k2(1.0);
  WendlandC2<3> k3(1.0);
  EXPECT_NEAR(lattice_sum<2>(0.01, 220, [&](const Vec<2>& x) { return k2.w(x.norm()); }), 1.0,
              1e-4);
  EXPECT_NEAR(lattice_sum<3>(0.04, 55, [&](const Vec<3>& x) { return k3.w(x.norm()); }), 1.0, 1e-3);
}

TEST(Kernel, SeedPaperLatticeSums) {
  // REFERENCES.md: sum W V = 0.9998 at h = 1.2 dx and 0.9999 at h = 1.3 dx.
  for (auto [ratio, expected] : {std::pair{1.2, 0.9998}, std::pair{1.3, 0.9999}}) {
    CubicSpline<2> k(ratio);
    EXPECT_NEAR(lattice_sum<2>(1.0, 4, [&](const Vec<2>& x) { return k.w(x.norm()); }), expected,
                1e-4)
        << "h/dx = " << ratio;
  }
}

TEST(Kernel, GradientMatchesFiniteDifference) {
  CubicSpline<2> c(0.7);
  WendlandC2<3> w(0.7);
  for (double r = 0.05; r < 1.4; r += 0.05) {
    const double e = 1e-6;
    EXPECT_NEAR(c.dw_over_r(r) * r, (c.w(r + e) - c.w(r - e)) / (2 * e), 1e-6) << r;
    EXPECT_NEAR(w.dw_over_r(r) * r, (w.w(r + e) - w.w(r - e)) / (2 * e), 1e-6) << r;
  }
  EXPECT_EQ(c.w(1.4), 0.0);
  EXPECT_EQ(c.dw_over_r(1.41), 0.0);
}

TEST(Kernel, GradientConsistencyOnALattice) {
  // sum_j V_j grad W_ij = 0 and -sum_j V_j x_ij (x) grad W_ij = I within a few per cent.
  CubicSpline<2> k(1.3);
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  Eigen::Matrix2d m = Eigen::Matrix2d::Zero();
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) {
      if (!i && !j) continue;
      const Vec<2> xij(-i, -j);  // x_i = 0
      const Vec<2> grad = xij * k.dw_over_r(xij.norm());
      g += grad;
      m -= xij * grad.transpose();
    }
  EXPECT_LT(g.norm(), 1e-12);
  EXPECT_NEAR(m(0, 0), 1.0, 0.02);
  EXPECT_NEAR(m(1, 1), 1.0, 0.02);
  EXPECT_NEAR(m(0, 1), 0.0, 1e-12);
}
