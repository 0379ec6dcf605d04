// Reads a seepage coupling of a case: the porous solid and the fluid it joins (soil and water
// today), the seepage law from the registry. The fluid takes its pore form; the soil's initial
// stress takes its buoyancy.
#pragma once

#include <cstdint>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/fluid_layer.hpp"
#include "core/phase.hpp"
#include "core/solid_layer.hpp"
#include "phases/couplings/coupling_model.hpp"
#include "phases/couplings/seepage.hpp"
#include "phases/couplings/seepage_law.hpp"

namespace geosph {

template <int D>
std::unique_ptr<SeepageCoupling<D>> make_seepage_coupling(const Config& c,
                                                          CouplingContext<D>& ctx) {
  // Any porous solid and any fluid: the phases are known by what they are, not by model.
  SolidLayer* soil = nullptr;
  FluidLayer* water = nullptr;
  for (Phase<D>* p : ctx.between) {
    if (p->solid() && !soil)
      soil = p->solid();
    else if (p->fluid() && !water)
      water = p->fluid();
  }
  if (ctx.between.size() != 2 || !soil || !water)
    c.fail("between", "a seepage coupling is between one soil (solid) and one fluid layer");
  auto& world = ctx.world;
  const std::string soil_name = world.layers[soil->layer()].name();
  const std::string water_name = world.layers[water->layer()].name();
  // One seepage coupling per soil: a second would overwrite the first's conductivity and pore
  // pressure at the soil (a soil whose pores water and air share is the unsaturated coupling's).
  if (world.layers[soil->layer()].has_scalar(kHydraulicConductivity))
    c.fail("between", "layer '" + soil_name +
                          "' is joined by a seepage coupling already; one soil takes one pore "
                          "fluid");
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
  p.water_density = water->reference_density();
  p.water_porosity = c.choice("drag_porosity", "soil", {"soil", "water"}) == "water";
  p.momentum_conserving =
      c.choice("implicit_drag", "frozen_partner", {"frozen_partner", "momentum_conserving"}) ==
      "momentum_conserving";
  p.rigid_soil = soil->rigid();
  if (p.rigid_soil && p.momentum_conserving)
    c.fail("implicit_drag", "layer '" + soil_name +
                                "' is rigid: its velocity is not solved for; give "
                                "frozen_partner (the water's drag toward the fixed skeleton)");
  // Walls that hold both layers continue the soil's porosity into themselves.
  std::vector<std::size_t> soil_walls;
  for (const auto& held : ctx.walls)
    if (held.count(soil_name) && held.count(water_name)) soil_walls.push_back(held.at(soil_name));
  if (p.momentum_conserving) {
    // The pair solve's rows: each water-soil pair twice (index and K), as many pairs per water
    // particle as lattice points in the kernel's support (pi r^2 / dx^2 in 2D, 4/3 pi r^3 / dx^3
    // in 3D); per particle of either layer five conjugate-gradient vectors and a diagonal, per
    // water particle its row's bookkeeping.
    const double reach = kernel_support(world.kernel) / world.dx;
    const double pairs = D == 2 ? std::numbers::pi * reach * reach
                                : 4.0 / 3.0 * std::numbers::pi * reach * reach * reach;
    const double rows = 5.0 * sizeof(Vec<D>) + sizeof(double);
    const double water_rows = sizeof(std::uint32_t) + 3.0 * sizeof(double) + sizeof(Vec<D>);
    world.layers[water->layer()].add_scratch_bytes(
        pairs * 2.0 * (sizeof(std::uint32_t) + sizeof(double)) + rows + water_rows);
    world.layers[soil->layer()].add_scratch_bytes(rows);
  }
  std::unique_ptr<RetentionLaw> retention;
  if (c.has("retention")) {
    const Config rc = c.child("retention");
    const std::string rmodel = rc.string("model");
    retention = make_retention_law(rc, ctx.retention_laws);
    // Saturated up to the air-entry head, the water's pressure would jump from 0 to the
    // suction there as its saturation falls below 1.
    if (retention->air_entry_head() > 0.0)
      rc.fail("model", "retention model '" + rmodel +
                           "' has an air-entry head, which the layered unsaturated water cannot "
                           "take yet: give a law without one (van_genuchten, gardner, linear, "
                           "liakopoulos) or use the richards coupling");
    // The mixture-flux continuity carries a saturated water's partial density along the
    // porosity; unsaturated, the partial density is the water's own.
    if (world.layers[water->layer()].has_vector(kWaterFlux))
      c.fail("retention",
             "an unsaturated seepage coupling needs the water's continuity 'volume' "
             "or 'mass', not 'mixture_flux' (layer '" +
                 water_name + "')");
    world.layers[water->layer()].add_scalar(kSaturation, 1.0);
    world.layers[water->layer()].add_scalar(kCapillaryPressure, 0.0);
    water->hold_suction();
  }
  world.layers[water->layer()].add_scalar(kPorosity, 1.0);
  water->make_porous();
  soil->set_pore_fluid_density(p.water_density);
  auto coupling = std::make_unique<SeepageCoupling<D>>(soil->layer(), water->layer(), soil_walls,
                                                       water->dummy_walls(), p, std::move(law),
                                                       std::move(retention), water);
  coupling->declare_fields(world.layers[soil->layer()]);
  ctx.overlapping = true;
  return coupling;
}

}  // namespace geosph
