// Hooke's law in rate form with the Jaumann rate: dsigma/dt = w sigma - sigma w + 2G e' + K tr(e)
// I.
#pragma once

#include <cmath>

#include "constitutive/soil/soil_model.hpp"

namespace geosph {

class LinearElastic final : public SoilModel {
 public:
  LinearElastic(double young, double poisson)
      : k_(young / (3.0 * (1.0 - 2.0 * poisson))), g_(young / (2.0 * (1.0 + poisson))) {}
  static std::vector<ParamSpec> parameters() {
    return {{"young_modulus", "Pa", NAN, 0.0, 1e13, "E", true},
            {"poisson_ratio", "-", 0.3, -0.999, 0.4999, "nu, in (-1, 0.5)", false}};
  }
  double bulk_modulus() const override { return k_; }
  double shear_modulus() const override { return g_; }

  static Mat3 elastic_rate(const Mat3& strain_rate, double k, double g) {
    const double tr = strain_rate.trace();
    return 2.0 * g * (strain_rate - tr / 3.0 * Mat3::Identity()) + k * tr * Mat3::Identity();
  }

  void rates(const SoilPoints& pts, const SoilPointRates& out) const override {
    for (std::size_t i = 0; i < pts.size(); ++i)
      out.stress[i] =
          jaumann_rotation(pts.stress[i], pts.spin[i]) + elastic_rate(pts.strain_rate[i], k_, g_);
  }

 private:
  double k_, g_;
};

}  // namespace geosph
