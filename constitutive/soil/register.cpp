#include "constitutive/soil/drucker_prager.hpp"
#include "constitutive/soil/linear_elastic.hpp"

namespace geosph {

void register_soil_models(SoilModelRegistry& r) {
  r.add(
      "linear_elastic",
      [](const Config& c) -> std::unique_ptr<SoilModel> {
        auto p = c.params(LinearElastic::parameters());
        return std::make_unique<LinearElastic>(p["young_modulus"], p["poisson_ratio"]);
      },
      LinearElastic::parameters(), "Hooke's law with the Jaumann stress rate");
  r.add(
      "drucker_prager",
      [](const Config& c) -> std::unique_ptr<SoilModel> {
        const std::string matching = c.choice("matching", "mohr_coulomb_plane_strain",
                                              {"mohr_coulomb_plane_strain", "seed_paper"});
        auto p = c.params(DruckerPrager::parameters());
        if (p["dilatancy_angle"] > p["friction_angle"])
          c.fail("dilatancy_angle", "must not exceed friction_angle (" +
                                        std::to_string(p["friction_angle"]) + " deg)");
        return std::make_unique<DruckerPrager>(
            p["young_modulus"], p["poisson_ratio"], p["cohesion"], p["friction_angle"],
            p["dilatancy_angle"],
            matching == "seed_paper" ? DruckerPrager::Matching::seed_paper
                                     : DruckerPrager::Matching::mohr_coulomb_plane_strain);
      },
      DruckerPrager::parameters(),
      "Drucker-Prager elastic-perfectly-plastic, plane-strain Mohr-Coulomb match, tension "
      "cracking");
}

}  // namespace geosph
