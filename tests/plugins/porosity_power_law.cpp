// A seepage law from a plugin: a power law of the porosity, k = k_ref (n / n_ref)^m, the
// conductivity following the porosity of each soil particle.
#include <cmath>
#include <memory>
#include <vector>

#include "apps/case/plugin_api.hpp"

namespace {

class PorosityPowerLaw final : public geosph::SeepageLaw {
 public:
  PorosityPowerLaw(double k_ref, double n_ref, double exponent)
      : k_ref_(k_ref), n_ref_(n_ref), exponent_(exponent) {}
  static std::vector<geosph::ParamSpec> parameters() {
    return {{"reference_conductivity", "m/s", NAN, 0.0, 1e300, "k at the reference porosity", true},
            {"reference_porosity", "-", NAN, 0.0, 1.0, "n_ref", true},
            {"exponent", "-", 3.0, 0.0, 20.0, "m"}};
  }
  void resistance(const geosph::SeepagePoints& p,
                  const geosph::SeepageResistance& out) const override {
    for (std::size_t i = 0; i < p.porosity.size(); ++i)
      out.conductivity[i] = k_ref_ * std::pow(p.porosity[i] / n_ref_, exponent_);
  }

 private:
  double k_ref_, n_ref_, exponent_;
};

}  // namespace

GEOSPH_PLUGIN(registries) {
  registries.seepage_laws.add(
      "porosity_power_law",
      [](const geosph::Config& c) -> std::unique_ptr<geosph::SeepageLaw> {
        auto p = c.params(PorosityPowerLaw::parameters());
        return std::make_unique<PorosityPowerLaw>(p["reference_conductivity"],
                                                  p["reference_porosity"], p["exponent"]);
      },
      PorosityPowerLaw::parameters(), "k = k_ref (n / n_ref)^m (test plugin)");
}
