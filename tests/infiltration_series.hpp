// The 1D linear infiltration of REFERENCES 5 (rigid column L = 1 m, n = 0.3, k = 5e-3 m/s,
// a_v gamma_w = 0.981 per metre, initial pressure head -0.5097 m, zero held at the top, no flux
// at the base): the Terzaghi-type series psi / psi0 = sum 2 / M sin(M (L - z) / L) exp(-M^2 Tv).
#pragma once

#include <cmath>
#include <numbers>

namespace geosph::testing_support {

inline constexpr double kInfiltrationDiffusivity = 5.0e-3 / (0.3 * 0.981);  // C, m^2/s

inline double linear_infiltration_head(double z, double t) {
  double u = 0.0;
  for (int m = 0; m < 400; ++m) {
    const double big_m = std::numbers::pi * (2 * m + 1) / 2.0;
    u += 2.0 / big_m * std::sin(big_m * (1.0 - z)) *
         std::exp(-big_m * big_m * kInfiltrationDiffusivity * t);
  }
  return -0.5097 * u;
}

}  // namespace geosph::testing_support
