// Reads the water section of a case: density, equation of state, viscosity, XSPH, diffusion.
#pragma once

#include <memory>

#include "phases/water/water_phase.hpp"

namespace geosph {

template <int D>
std::unique_ptr<WaterPhase<D>> make_water_phase(const Config& c, World<D>& w, std::size_t layer,
                                                const EosRegistry& eos_registry) {
  const double rho0 = c.number("density", 1000.0, Range::positive());
  const Config eos_cfg = c.child("eos");
  const std::string model = eos_cfg.string("model", "tait");
  if (!eos_registry.contains(model)) eos_cfg.fail("model", eos_registry.unknown_message(model));
  std::unique_ptr<EquationOfState> eos;
  try {
    eos = eos_registry.create(model, eos_cfg, rho0);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string(e.what()) + " (equation of state '" + model + "')");
  }
  WaterParameters p;
  const Config visc = c.child_or_empty("viscosity");
  p.alpha = visc.number("alpha", 0.02, Range::non_negative());
  p.beta = visc.number("beta", 0.0, Range::non_negative());
  visc.done();
  p.xsph = c.number("xsph", 0.001, Range::closed(0.0, 1.0));
  p.density_diffusion = c.number("density_diffusion", 0.1, Range::closed(0.0, 1.0));
  p.renormalised_diffusion = c.choice("density_diffusion_gradient", "hydrostatic",
                                      {"hydrostatic", "renormalised"}) == "renormalised";
  p.normalised_pressure_gradient =
      c.choice("pore_pressure_gradient", "plain", {"plain", "normalised"}) == "normalised";
  const std::string continuity =
      c.choice("pore_continuity", "volume", {"volume", "mass", "mixture_flux"});
  using Continuity = WaterParameters::PoreContinuity;
  p.pore_continuity = continuity == "mass"           ? Continuity::mass
                      : continuity == "mixture_flux" ? Continuity::mixture_flux
                                                     : Continuity::volume;
  p.wall_no_slip = c.choice("wall_slip", "no_slip", {"no_slip", "free_slip"}) == "no_slip";
  p.hydrostatic_start =
      c.choice("initial_pressure", "hydrostatic", {"hydrostatic", "none"}) == "hydrostatic";
  auto phase = std::make_unique<WaterPhase<D>>(layer, std::move(eos), p);
  phase->declare_fields(w.layers[layer]);
  return phase;
}

}  // namespace geosph
