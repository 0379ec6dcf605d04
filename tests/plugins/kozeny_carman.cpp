// A seepage law from a plugin: Kozeny-Carman, k = k_ref (n^3 / (1 - n)^2) / (n_ref^3 /
// (1 - n_ref)^2), the conductivity following the porosity of each soil particle.
#include <memory>
#include <vector>

#include "apps/case/plugin_api.hpp"

namespace {

double carman(double n) {
  return n * n * n / ((1.0 - n) * (1.0 - n));
}

class KozenyCarman final : public geosph::SeepageLaw {
 public:
  KozenyCarman(double k_ref, double n_ref) : k_ref_(k_ref), n_ref_(n_ref) {}
  static std::vector<geosph::ParamSpec> parameters() {
    return {{"reference_conductivity", "m/s", NAN, 0.0, 1e300, "k at the reference porosity", true},
            {"reference_porosity", "-", NAN, 0.0, 1.0, "n_ref", true}};
  }
  void resistance(const geosph::SeepagePoints& p,
                  const geosph::SeepageResistance& out) const override {
    for (std::size_t i = 0; i < p.porosity.size(); ++i)
      out.conductivity[i] = k_ref_ * carman(p.porosity[i]) / carman(n_ref_);
  }

 private:
  double k_ref_, n_ref_;
};

}  // namespace

GEOSPH_PLUGIN(registries) {
  registries.seepage_laws.add(
      "kozeny_carman",
      [](const geosph::Config& c) -> std::unique_ptr<geosph::SeepageLaw> {
        auto p = c.params(KozenyCarman::parameters());
        return std::make_unique<KozenyCarman>(p["reference_conductivity"], p["reference_porosity"]);
      },
      KozenyCarman::parameters(), "Kozeny-Carman conductivity of the porosity (test plugin)");
}
