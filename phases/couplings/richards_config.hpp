// Reads a Richards coupling of a case: the soil layer it acts on (one, with its porosity), the
// retention law from the registry, the saturated conductivity, the initial pressure head (a
// number or a profile against height), held-head zones, inflow zones and rain.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/phase.hpp"
#include "phases/couplings/coupling_model.hpp"
#include "phases/couplings/richards.hpp"
#include "phases/couplings/seepage_laws.hpp"

namespace geosph {

template <int D>
std::unique_ptr<RichardsCoupling<D>> make_richards_coupling(const Config& c,
                                                            CouplingContext<D>& ctx) {
  if (ctx.between.size() != 1 || !ctx.between[0]->solid())
    c.fail("between", "a richards coupling acts on one soil layer: [soil]");
  Phase<D>* soil = ctx.between[0];
  auto& world = ctx.world;
  const std::string soil_name = world.layers[soil->layer()].name();
  const double grain = soil->solid()->grain_density();
  if (grain <= 0.0)
    c.fail("between",
           "a richards coupling needs the porosity and grain_density of layer '" + soil_name + "'");
  RichardsParameters p;
  p.porosity = 1.0 - soil->wall_density() / grain;
  p.saturated_conductivity = c.number("hydraulic_conductivity", Range::positive());
  p.specific_storage = c.number("specific_storage", 0.0, Range::non_negative());
  p.unsaturated_storage = c.boolean("unsaturated_storage", false);
  if (p.unsaturated_storage && !(p.specific_storage > 0.0))
    c.fail("unsaturated_storage",
           "the storage of the water-filled pores needs specific_storage > 0");
  const double g = world.gravity.norm();
  p.water_density = c.number("water_density", 1000.0, Range::positive());
  p.unit_weight = p.water_density * (g > 0.0 ? g : kStandardGravity);
  p.rigid_soil = soil->solid()->rigid();
  p.initial_k0 = soil->solid()->initial_k0();
  if (!p.rigid_soil) soil->solid()->set_pore_pressure_field(kMeanPorePressure);
  const Config lc = c.child("retention");
  const std::string model = lc.string("model");
  std::unique_ptr<RetentionLaw> law = make_retention_law(lc, ctx.retention_laws);
  if (law->air_entry_head() > 0.0 && !(p.specific_storage > 0.0))
    c.fail("specific_storage",
           "retention model '" + model +
               "' keeps the soil saturated up to its air-entry head, where only the storage sets "
               "the pressure head: give specific_storage > 0 (1e-3 1/m is a soft soil's)");
  const PiecewiseLinear initial = piecewise_linear(c, "initial_pressure_head", "height");
  std::vector<HeadZone<D>> held;
  for (const auto& z : c.list("held")) {
    HeadZone<D> zone{z.vec<D>("min"), z.vec<D>("max"), 0.0, std::nullopt};
    if (z.has("pressure_head") == z.has("head"))
      z.fail_here("a held zone gives head (total, m) or pressure_head (m), one of them");
    if (z.has("pressure_head"))
      zone.pressure_head = piecewise_linear(z, "pressure_head", "height");
    else
      zone.total_head = z.number("head");
    z.done();
    held.push_back(zone);
  }
  std::vector<InflowZone<D>> inflow;
  for (const auto& z : c.list("inflow")) {
    InflowZone<D> zone{z.vec<D>("min"), z.vec<D>("max"), piecewise_linear(z, "flux", "time")};
    z.done();
    inflow.push_back(std::move(zone));
  }
  // Rain in mm/h on the particles of a zone (the surface row), ponding where they saturate.
  for (const auto& z : c.list("rain")) {
    std::vector<std::array<double, 2>> points;
    const PiecewiseLinear intensity = piecewise_linear(z, "intensity", "time");
    for (const auto& [t, mm_per_hour] : intensity.points()) {
      if (mm_per_hour < 0.0) z.fail("intensity", "rain is not negative (mm/h)");
      points.push_back({t, mm_per_hour / 3.6e6});
    }
    InflowZone<D> zone{z.vec<D>("min"), z.vec<D>("max"), PiecewiseLinear(std::move(points)), true};
    z.done();
    inflow.push_back(std::move(zone));
  }
  // The walls that hold the soil are impermeable to it, but for those water enters through.
  std::vector<std::size_t> walls;
  std::vector<ParticleSet<D>*> wall_sets;
  for (const auto& made : ctx.walls)
    if (made.count(soil_name)) {
      walls.push_back(made.at(soil_name));
      wall_sets.push_back(&world.layers[walls.back()]);
    }
  // Walls with a face condition: a flux in, or a pressure head held (a drained face).
  std::map<std::size_t, PiecewiseLinear> wall_flux, wall_pressure;
  std::set<std::size_t> seepage_faces;
  for (const auto& f : c.list("faces")) {
    const std::string name = f.string("wall");
    std::size_t layer = world.layers.size();
    for (std::size_t wl : walls)
      if (world.layers[wl].name() == name || world.layers[wl].name() == name + "_" + soil_name)
        layer = wl;
    if (layer == world.layers.size())
      f.fail("wall", "no wall named '" + name + "' holds layer '" + soil_name + "'");
    if (wall_flux.count(layer) || wall_pressure.count(layer) || seepage_faces.count(layer))
      f.fail("wall", "wall '" + name + "' has a face condition already");
    if (int(f.has("flux")) + int(f.has("pressure_head")) + int(f.has("seepage_face")) != 1)
      f.fail_here(
          "a face gives flux (m/s in), pressure_head (m, held) or seepage_face: true, one of them");
    if (f.has("flux"))
      wall_flux.emplace(layer, piecewise_linear(f, "flux", "time"));
    else if (f.has("pressure_head"))
      wall_pressure.emplace(layer, piecewise_linear(f, "pressure_head", "time"));
    else if (f.boolean("seepage_face", false))
      seepage_faces.insert(layer);
    else
      f.fail("seepage_face", "a face that is no seepage face needs no entry (walls are shut)");
    f.done();
  }
  auto coupling = std::make_unique<RichardsCoupling<D>>(
      soil->layer(), walls, p, std::move(law), std::move(held), std::move(inflow), initial,
      std::move(wall_flux), std::move(wall_pressure), std::move(seepage_faces));
  coupling->declare_fields(world.layers[soil->layer()], wall_sets);
  return coupling;
}

}  // namespace geosph
