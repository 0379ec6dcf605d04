#include "phases/phase_model.hpp"
#include "phases/soil/soil_config.hpp"
#include "phases/water/water_config.hpp"

namespace geosph {

template <int D>
void register_phases(PhaseRegistry<D>& r) {
  r.add(
      "water",
      [](const Config& c, PhaseContext<D>& ctx) -> std::unique_ptr<Phase<D>> {
        return make_fluid_phase<D>(c, ctx.world, ctx.layer, ctx.equations_of_state,
                                   water_defaults());
      },
      fluid_parameters(water_defaults()),
      "weakly compressible water (seed paper): continuity, momentum, artificial viscosity, XSPH, "
      "delta-SPH; pore water where a seepage coupling joins it to a soil");
  r.add(
      "air",
      [](const Config& c, PhaseContext<D>& ctx) -> std::unique_ptr<Phase<D>> {
        return make_fluid_phase<D>(c, ctx.world, ctx.layer, ctx.equations_of_state, air_defaults());
      },
      fluid_parameters(air_defaults()),
      "air, the water's fluid form with an isothermal ideal gas; an immiscible coupling joins it "
      "to the water at their interface");
  r.add(
      "soil",
      [](const Config& c, PhaseContext<D>& ctx) -> std::unique_ptr<Phase<D>> {
        return make_soil_phase<D>(c, ctx.world, ctx.layer, ctx.soil_models);
      },
      {{"density", "kg/m^3", NAN, 0.0, 1e300,
        "dry bulk density (required unless porosity and grain_density are given)", true, "none"},
       {"porosity", "-", NAN, 0.0, 1.0, "n, with grain_density: the partial density (1 - n) rho_s",
        true, "none"},
       {"grain_density", "kg/m^3", NAN, 0.0, 1e300, "rho_s", true, "none"},
       ParamSpec::table("law", "soil model {model: drucker_prager, ...}"),
       {"viscosity.alpha", "-", 0.1, 0.0, 1e300, "Monaghan artificial viscosity, linear"},
       {"viscosity.beta", "-", 0.0, 0.0, 1e300, "Monaghan artificial viscosity, quadratic"},
       {"artificial_stress.epsilon", "-", 0.5, 0.0, 1.0, "Gray et al. (0: off)"},
       {"artificial_stress.exponent", "-", 2.55, 1.0, 10.0, "n of (W / W(dx))^n"},
       {"stress_regularisation", "steps", 0, 0, 1000,
        "every N steps the flowing soil's stress is its neighbours' linear fit (0: off)"},
       {"damping.coefficient", "-", 0.0, 0.0, 1.0, "xi of -xi sqrt(E / (rho h^2)) v"},
       {"damping.until", "s", 0.0, 0.0, 1e300, "damping acts before this time"},
       ParamSpec::choice("initial_stress.model", {"k0", "none"}, "k0",
                         "k0: geostatic, sigma_h = K0 sigma_v"),
       {"initial_stress.k0", "-", 0, 0.0, 10.0, "K0", false, "nu / (1 - nu)"},
       {"initial_stress.water_table", "m", 0, -1e300, 1e300, "buoyant weight below it", false,
        "none"},
       ParamSpec::choice("rigid", {"false", "true"}, "false",
                         "true: a fixed porous skeleton (no motion, no stress change, no time "
                         "step of its own), for flow through it"),
       ParamSpec::table("blocks", "list of {min, max, velocity, surface, bottom}")},
      "soil skeleton (Bui et al. 2008): stress SPH with a law of the soil-model registry, "
      "artificial viscosity and stress, K0 start");
}

template void register_phases<2>(PhaseRegistry<2>&);
template void register_phases<3>(PhaseRegistry<3>&);

}  // namespace geosph
