// Reads couplings.seepage of a case: the drag law and the soil's hydraulic conductivity.
#pragma once

#include <memory>
#include <vector>

#include "core/config.hpp"
#include "phases/couplings/seepage.hpp"

namespace geosph {

template <int D>
std::unique_ptr<SeepageCoupling<D>> make_seepage_coupling(
    const Config& c, std::size_t soil, std::size_t water, std::vector<std::size_t> soil_walls,
    std::vector<std::size_t> water_walls, double grain_density, double water_density) {
  c.choice("model", "darcy", {"darcy"});
  SeepageParameters p;
  p.grain_density = grain_density;
  p.water_density = water_density;
  p.hydraulic_conductivity = c.number("hydraulic_conductivity", Range::positive());
  return std::make_unique<SeepageCoupling<D>>(soil, water, std::move(soil_walls),
                                              std::move(water_walls), p);
}

}  // namespace geosph
