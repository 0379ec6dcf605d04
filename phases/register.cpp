#include "phases/phase_model.hpp"
#include "phases/soil/soil_config.hpp"
#include "phases/water/water_config.hpp"

namespace geosph {

template <int D>
void register_phases(PhaseRegistry<D>& r) {
  r.add(
      "water",
      [](const Config& c, PhaseContext<D>& ctx) -> std::unique_ptr<Phase<D>> {
        return make_water_phase<D>(c, ctx.world, ctx.layer, ctx.equations_of_state);
      },
      {{"density", "kg/m^3", 1000.0, 0.0, 1e300, "reference density rho0", true},
       ParamSpec::table("eos", "equation of state {model: tait, sound_speed: ...}"),
       {"viscosity.alpha", "-", 0.02, 0.0, 1e300, "Monaghan artificial viscosity, linear"},
       {"viscosity.beta", "-", 0.0, 0.0, 1e300, "Monaghan artificial viscosity, quadratic"},
       {"xsph", "-", 0.001, 0.0, 1.0, "XSPH epsilon"},
       {"density_diffusion", "-", 0.1, 0.0, 1.0, "delta-SPH coefficient (0: off)"},
       ParamSpec::choice("pore_pressure_gradient", {"plain", "normalised"}, "plain",
                         "pore water's pressure force divided by the kernel's first moment where "
                         "it is above 1, so that a linear pressure field has its own gradient"),
       ParamSpec::choice("pore_continuity", {"volume", "mass", "mixture_flux"}, "volume",
                         "pore water's continuity: rho_i sum_j V_j v_ij . grad W, sum_j m_j v_ij "
                         ". grad W (the rate of the kernel sum of the water's mass), or the "
                         "intrinsic density from the divergence of n v_w + (1 - n) v_s"),
       ParamSpec::choice("density_diffusion_gradient", {"hydrostatic", "renormalised"},
                         "hydrostatic",
                         "what the diffusion leaves alone: rho0 g / c0^2 (Molteni & Colagrossi) or "
                         "the renormalised local gradient (Antuono et al. 2010: no numerical "
                         "seepage in pore water)"),
       ParamSpec::choice("wall_slip", {"no_slip", "free_slip"}, "no_slip", "at dummy walls"),
       ParamSpec::choice("initial_pressure", {"hydrostatic", "none"}, "hydrostatic",
                         "hydrostatic: the density of the pressure below the block's top"),
       ParamSpec::table("blocks", "list of {min, max, velocity, surface, bottom, pressure, head}")},
      "weakly compressible water (seed paper): continuity, momentum, artificial viscosity, XSPH, "
      "delta-SPH; pore water where a seepage coupling joins it to a soil");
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
