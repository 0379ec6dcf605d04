// Reads a seepage coupling of a case: the soil and the water it joins, the drag law from the
// registry. The water becomes pore water; the soil's initial stress takes its buoyancy.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "phases/couplings/coupling_model.hpp"
#include "phases/couplings/seepage.hpp"
#include "phases/couplings/seepage_law.hpp"
#include "phases/soil/soil_phase.hpp"
#include "phases/water/water_phase.hpp"

namespace geosph {

template <int D>
std::unique_ptr<SeepageCoupling<D>> make_seepage_coupling(const Config& c,
                                                          CouplingContext<D>& ctx) {
  SoilPhase<D>* soil = nullptr;
  WaterPhase<D>* water = nullptr;
  for (Phase<D>* p : ctx.between) {
    if (auto* s = dynamic_cast<SoilPhase<D>*>(p); s && !soil)
      soil = s;
    else if (auto* w = dynamic_cast<WaterPhase<D>*>(p); w && !water)
      water = w;
  }
  if (ctx.between.size() != 2 || !soil || !water)
    c.fail("between", "a seepage coupling is between one soil and one water layer");
  auto& world = ctx.world;
  const std::string soil_name = world.layers[soil->layer()].name();
  const std::string water_name = world.layers[water->layer()].name();
  if (soil->grain_density() <= 0.0)
    c.fail("between",
           "a seepage coupling needs the porosity and grain_density of layer '" + soil_name + "'");
  const Config lc = c.child("law");
  const std::string model = lc.string("model", "darcy");
  if (!ctx.seepage_laws.contains(model)) lc.fail("model", ctx.seepage_laws.unknown_message(model));
  std::unique_ptr<SeepageLaw> law;
  try {
    law = ctx.seepage_laws.create(model, lc);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string(e.what()) + " (seepage model '" + model + "')");
  }
  SeepageParameters p;
  p.grain_density = soil->grain_density();
  p.water_density = water->eos().reference_density();
  // Walls that hold both layers continue the soil's porosity into themselves.
  std::vector<std::size_t> soil_walls;
  for (const auto& held : ctx.walls)
    if (held.count(soil_name) && held.count(water_name)) soil_walls.push_back(held.at(soil_name));
  water->make_porous(world.layers[water->layer()]);
  soil->set_pore_fluid_density(p.water_density);
  auto coupling = std::make_unique<SeepageCoupling<D>>(soil->layer(), water->layer(), soil_walls,
                                                       water->dummy_walls(), p, std::move(law));
  coupling->declare_fields(world.layers[soil->layer()]);
  ctx.overlapping = true;
  return coupling;
}

}  // namespace geosph
