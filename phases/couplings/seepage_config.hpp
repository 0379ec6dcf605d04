// Reads couplings.seepage of a case: the drag law from the registry and its parameters.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "phases/couplings/seepage.hpp"
#include "phases/couplings/seepage_law.hpp"

namespace geosph {

template <int D>
std::unique_ptr<SeepageCoupling<D>> make_seepage_coupling(
    const Config& c, std::size_t soil, std::size_t water, std::vector<std::size_t> soil_walls,
    std::vector<std::size_t> water_walls, double grain_density, double water_density,
    const SeepageLawRegistry& laws) {
  const std::string model = c.string("model", "darcy");
  if (!laws.contains(model)) c.fail("model", laws.unknown_message(model));
  SeepageLaw law;
  try {
    law = laws.create(model, c);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string(e.what()) + " (seepage model '" + model + "')");
  }
  SeepageParameters p;
  p.grain_density = grain_density;
  p.water_density = water_density;
  p.hydraulic_conductivity = law.hydraulic_conductivity;
  return std::make_unique<SeepageCoupling<D>>(soil, water, std::move(soil_walls),
                                              std::move(water_walls), p);
}

}  // namespace geosph
