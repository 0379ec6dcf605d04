// Linear (isothermal) law: p = c0^2 (rho - rho0).
#pragma once

#include "constitutive/eos/equation_of_state.hpp"

namespace geosph {

class LinearEos final : public EquationOfStateBase<LinearEos> {
 public:
  LinearEos(double rho0, double c0) : rho0_(rho0), c0_(c0) {}
  static std::vector<ParamSpec> parameters() {
    return {{"sound_speed", "m/s", NAN, 0.0, 1e6, "sound speed c0", true}};
  }
  double reference_density() const override { return rho0_; }
  double reference_sound_speed() const override { return c0_; }
  double pressure(double rho) const override { return c0_ * c0_ * (rho - rho0_); }
  double density(double p) const override { return rho0_ + p / (c0_ * c0_); }
  double sound_speed(double) const override { return c0_; }

 private:
  double rho0_, c0_;
};

}  // namespace geosph
