// Kozeny-Carman: the hydraulic conductivity of each soil particle's current porosity, so that a
// loosening zone (a heave, a boil) grows more permeable. From the grain diameter,
// k = rho_w g n^3 d^2 / (180 mu (1 - n)^2) (REFERENCES 4), or scaled from a conductivity measured
// at a reference porosity, k = k_ref C(n) / C(n_ref), C(n) = n^3 / (1 - n)^2.
#pragma once

#include <cmath>
#include <vector>

#include "phases/couplings/seepage_laws.hpp"

namespace geosph {

class KozenyCarmanLaw final : public SeepageLaw {
 public:
  // grain_diameter NaN: the scaled form.
  KozenyCarmanLaw(double grain_diameter, double viscosity, double reference_conductivity,
                  double reference_porosity)
      : d_(grain_diameter),
        mu_(viscosity),
        k_ref_(reference_conductivity),
        n_ref_(reference_porosity) {}
  static std::vector<ParamSpec> parameters() {
    return {{"grain_diameter", "m", NAN, 0.0, 1e300, "d, the mean grain size", true, "none"},
            {"viscosity", "Pa s", 1.0e-3, 0.0, 1e300, "dynamic viscosity of the pore water", true},
            {"reference_conductivity", "m/s", NAN, 0.0, 1e300,
             "k measured at the reference porosity (instead of d)", true, "none"},
            {"reference_porosity", "-", NAN, 0.0, 1.0, "n_ref of that k", true, "none"}};
  }
  static double carman(double n) { return n * n * n / ((1.0 - n) * (1.0 - n)); }
  void resistance(const SeepagePoints& p, const SeepageResistance& out) const override {
    for (std::size_t i = 0; i < p.porosity.size(); ++i) {
      const double n = p.porosity[i];
      out.conductivity[i] =
          std::isnan(d_) ? k_ref_ * carman(n) / carman(n_ref_)
                         : p.fluid_density * kStandardGravity * d_ * d_ * carman(n) / (180.0 * mu_);
    }
  }

 private:
  double d_, mu_, k_ref_, n_ref_;
};

}  // namespace geosph
