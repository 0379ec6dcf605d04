// Tait: p = B ((rho/rho0)^gamma - 1), B = rho0 c0^2 / gamma (seed paper, gamma = 7).
#pragma once

#include "constitutive/eos/equation_of_state.hpp"

namespace geosph {

class TaitEos final : public EquationOfStateBase<TaitEos> {
 public:
  TaitEos(double rho0, double c0, double gamma)
      : rho0_(rho0), c0_(c0), gamma_(gamma), b_(rho0 * c0 * c0 / gamma) {}
  static std::vector<ParamSpec> parameters() {
    return {{"sound_speed", "m/s", NAN, 0.0, 1e6, "reference sound speed c0", true},
            {"gamma", "-", 7.0, 1.0, 20.0, "polytropic exponent", false}};
  }
  double reference_density() const override { return rho0_; }
  double reference_sound_speed() const override { return c0_; }
  double pressure(double rho) const override {
    const double ratio = rho / rho0_;
    return b_ * (gamma_ == 7.0 ? seventh(ratio) : std::pow(ratio, gamma_)) - b_;
  }
  double density(double p) const override {
    return rho0_ * std::pow(std::max(p / b_ + 1.0, 1e-6), 1.0 / gamma_);
  }
  double sound_speed(double rho) const override {
    return c0_ * std::pow(rho / rho0_, 0.5 * (gamma_ - 1.0));
  }

 private:
  static double seventh(double r) {
    const double r2 = r * r;
    return r2 * r2 * r2 * r;
  }
  double rho0_, c0_, gamma_, b_;
};

}  // namespace geosph
