#include "constitutive/eos/linear.hpp"
#include "constitutive/eos/tait.hpp"

namespace geosph {

void register_equations_of_state(EosRegistry& r) {
  r.add(
      "tait",
      [](const Config& c, double rho0) -> std::unique_ptr<EquationOfState> {
        auto p = c.params(TaitEos::parameters());
        return std::make_unique<TaitEos>(rho0, p["sound_speed"], p["gamma"]);
      },
      TaitEos::parameters(), "Tait (Cole) equation, p = B((rho/rho0)^gamma - 1)");
  r.add(
      "linear",
      [](const Config& c, double rho0) -> std::unique_ptr<EquationOfState> {
        auto p = c.params(LinearEos::parameters());
        return std::make_unique<LinearEos>(rho0, p["sound_speed"]);
      },
      LinearEos::parameters(), "linear law, p = c0^2 (rho - rho0)");
}

}  // namespace geosph
