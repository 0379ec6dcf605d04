// Smoothing kernels with support 2h, chosen by name once per layer; std::visit happens outside
// the pair loops, so the loop body is a direct, inlinable call.
#pragma once

#include <cmath>
#include <numbers>
#include <string>
#include <variant>

#include "core/vec.hpp"

namespace geosph {

// The seed paper's cubic spline: sigma_D {2/3 - s^2 + s^3/2 (s<1); (2-s)^3/6 (s<2)}, s = r/h.
template <int D>
class CubicSpline {
 public:
  static constexpr const char* name = "cubic_spline";
  explicit CubicSpline(double h) : h_(h), inv_h_(1.0 / h), sigma_(normalisation(h)) {}
  double h() const { return h_; }
  double support() const { return 2.0 * h_; }
  double w(double r) const {
    const double s = r * inv_h_;
    if (s < 1.0) return sigma_ * (2.0 / 3.0 - s * s + 0.5 * s * s * s);
    if (s < 2.0) {
      const double t = 2.0 - s;
      return sigma_ * t * t * t / 6.0;
    }
    return 0.0;
  }
  // dW/dr divided by r, so that grad_i W_ij = x_ij * dw_over_r(r); finite at r -> 0.
  double dw_over_r(double r) const {
    const double s = r * inv_h_;
    if (s < 1.0) return sigma_ * inv_h_ * inv_h_ * (-2.0 + 1.5 * s);
    if (s < 2.0) {
      const double t = 2.0 - s;
      return -0.5 * sigma_ * inv_h_ * t * t / r;
    }
    return 0.0;
  }
  static double normalisation(double h) {
    if constexpr (D == 1) return 1.0 / h;
    if constexpr (D == 2) return 15.0 / (7.0 * std::numbers::pi * h * h);
    if constexpr (D == 3) return 3.0 / (2.0 * std::numbers::pi * h * h * h);
  }

 private:
  double h_, inv_h_, sigma_;
};

// Wendland C2: alpha_D (1 - q/2)^4 (2q + 1), q = r/h in [0, 2].
template <int D>
class WendlandC2 {
 public:
  static constexpr const char* name = "wendland_c2";
  explicit WendlandC2(double h) : h_(h), inv_h_(1.0 / h), alpha_(normalisation(h)) {}
  double h() const { return h_; }
  double support() const { return 2.0 * h_; }
  double w(double r) const {
    const double q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    const double t2 = t * t;
    return alpha_ * t2 * t2 * (2.0 * q + 1.0);
  }
  double dw_over_r(double r) const {
    const double q = r * inv_h_;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * alpha_ * inv_h_ * inv_h_ * t * t * t;
  }
  static double normalisation(double h) {
    if constexpr (D == 1) return 3.0 / (4.0 * h);
    if constexpr (D == 2) return 7.0 / (4.0 * std::numbers::pi * h * h);
    if constexpr (D == 3) return 21.0 / (16.0 * std::numbers::pi * h * h * h);
  }

 private:
  double h_, inv_h_, alpha_;
};

template <int D>
using Kernel = std::variant<CubicSpline<D>, WendlandC2<D>>;

template <int D>
inline double kernel_h(const Kernel<D>& k) {
  return std::visit([](const auto& kk) { return kk.h(); }, k);
}
template <int D>
inline double kernel_support(const Kernel<D>& k) {
  return std::visit([](const auto& kk) { return kk.support(); }, k);
}
template <int D>
inline double kernel_w(const Kernel<D>& k, double r) {
  return std::visit([r](const auto& kk) { return kk.w(r); }, k);
}

}  // namespace geosph
