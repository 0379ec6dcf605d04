// The built-in seepage laws: Darcy (constant k), Forchheimer (constant k and b), Ergun (k and b
// from the porosity and the grain diameter: 150 and 1.75, Ergun 1952).
#pragma once

#include <cmath>
#include <vector>

#include "phases/couplings/seepage_law.hpp"

namespace geosph {

inline constexpr double kStandardGravity = 9.81;  // m/s^2, in gamma_w = rho_w g

class DarcyLaw final : public SeepageLaw {
 public:
  explicit DarcyLaw(double k) : k_(k) {}
  static std::vector<ParamSpec> parameters() {
    return {{"hydraulic_conductivity", "m/s", NAN, 0.0, 1e300, "k of the soil (saturated)", true}};
  }
  void resistance(const SeepagePoints& p, const SeepageResistance& out) const override {
    for (std::size_t i = 0; i < p.porosity.size(); ++i) out.conductivity[i] = k_;
  }

 private:
  double k_;
};

class ForchheimerLaw final : public SeepageLaw {
 public:
  ForchheimerLaw(double k, double b) : k_(k), b_(b) {}
  static std::vector<ParamSpec> parameters() {
    return {{"hydraulic_conductivity", "m/s", NAN, 0.0, 1e300, "k of the soil (saturated)", true},
            {"inertial_coefficient", "s^2/m^2", NAN, 0.0, 1e300, "b of i = q / k + b q |q|"}};
  }
  void resistance(const SeepagePoints& p, const SeepageResistance& out) const override {
    for (std::size_t i = 0; i < p.porosity.size(); ++i) {
      out.conductivity[i] = k_;
      out.inertial[i] = b_;
    }
  }
  bool inertial() const override { return true; }

 private:
  double k_, b_;
};

// -dp/dx = 150 mu (1 - n)^2 / (n^3 d^2) q + 1.75 rho_w (1 - n) / (n^3 d) q |q|, as a gradient
// of head: k = rho_w g n^3 d^2 / (150 mu (1 - n)^2), b = 1.75 (1 - n) / (g n^3 d).
class ErgunLaw final : public SeepageLaw {
 public:
  ErgunLaw(double grain_diameter, double viscosity) : d_(grain_diameter), mu_(viscosity) {}
  static std::vector<ParamSpec> parameters() {
    return {{"grain_diameter", "m", NAN, 0.0, 1e300, "d, the mean grain size", true},
            {"viscosity", "Pa s", 1.0e-3, 0.0, 1e300, "dynamic viscosity of the pore water", true}};
  }
  void resistance(const SeepagePoints& p, const SeepageResistance& out) const override {
    const double g = kStandardGravity;
    for (std::size_t i = 0; i < p.porosity.size(); ++i) {
      const double n = p.porosity[i], solid = 1.0 - n, n3 = n * n * n;
      out.conductivity[i] = p.fluid_density * g * n3 * d_ * d_ / (150.0 * mu_ * solid * solid);
      out.inertial[i] = 1.75 * solid / (g * n3 * d_);
    }
  }
  bool inertial() const override { return true; }

 private:
  double d_, mu_;
};

}  // namespace geosph
