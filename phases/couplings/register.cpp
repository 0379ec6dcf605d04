#include "phases/couplings/coupling_model.hpp"
#include "phases/couplings/immiscible_config.hpp"
#include "phases/couplings/kozeny_carman_law.hpp"
#include "phases/couplings/richards_config.hpp"
#include "phases/couplings/seepage_config.hpp"
#include "phases/couplings/seepage_laws.hpp"

namespace geosph {

template <int D>
void register_couplings(CouplingRegistry<D>& r) {
  r.add(
      "seepage",
      [](const Config& c, CouplingContext<D>& ctx) -> std::unique_ptr<Component<D>> {
        return make_seepage_coupling<D>(c, ctx);
      },
      {ParamSpec::words("between", "the layers it joins: [soil layer, water layer]"),
       ParamSpec::table("law", "a seepage law {model: darcy, ...}"),
       ParamSpec::choice("drag_porosity", {"soil", "water"}, "soil",
                         "the n of each pair's drag: the soil particle's, or the porosity "
                         "interpolated at the water particle (kernel-smeared faces of a soil "
                         "body then resist as its inside)"),
       ParamSpec::choice("implicit_drag", {"frozen_partner", "momentum_conserving"},
                         "frozen_partner",
                         "each layer's velocity update toward its partners' current velocity, or "
                         "both layers solved at once pair by pair (momentum conserved exactly; "
                         "conjugate gradients, dearer)"),
       ParamSpec::table("retention",
                        "a retention law {model: van_genuchten, ...}: the water fills the pores "
                        "in part where its saturation rho / (n rho_w) is below 1, at the law's "
                        "suction, with the drag over k_r and Bishop's chi on the soil (no "
                        "air-entry laws)",
                        "none: saturated")},
      "soil and pore water as overlapping layers: porosity, pore pressure, buoyancy, implicit "
      "drag from a seepage law; unsaturated with a retention law");
  r.add(
      "richards",
      [](const Config& c, CouplingContext<D>& ctx) -> std::unique_ptr<Component<D>> {
        return make_richards_coupling<D>(c, ctx);
      },
      {ParamSpec::words("between", "the soil layer it acts on: [soil] (with porosity)"),
       ParamSpec::table("retention", "a retention law {model: van_genuchten, ...}"),
       {"hydraulic_conductivity", "m/s", NAN, 0.0, 1e300, "k_sat, saturated", true},
       {"specific_storage", "1/m", 0.0, 0.0, 1e300,
        "S_s where saturated (psi > 0, or psi > -h_b for a law with an air-entry head)"},
       ParamSpec::choice("unsaturated_storage", {"false", "true"}, "false",
                         "true: S_s acts on the water-filled pores where unsaturated too, theta = "
                         "n S + S_s S_e psi (the generalised Richards equation)"),
       {"water_density", "kg/m^3", 1000.0, 0.0, 1e300, "rho_w, for the pore pressure", true},
       ParamSpec::table("initial_pressure_head",
                        "m: a number, or [[height, pressure head], ...] along the vertical"),
       ParamSpec::table("held",
                        "list of {min, max, head or pressure_head}: heads held (m; pressure_head a "
                        "number or [[height, psi], ...])",
                        "none"),
       ParamSpec::table("faces",
                        "list of {wall, flux, pressure_head or seepage_face: true}: water in "
                        "across a wall's face (m/s), its pressure head held (m, a drained face), "
                        "or a seepage face (drained where the soil on it is saturated, shut "
                        "elsewhere: water only leaves); other walls are impermeable",
                        "none"),
       ParamSpec::table("inflow",
                        "list of {min, max, flux}: water in per unit area, m/s (a number or "
                        "[[time, flux], ...])",
                        "none"),
       ParamSpec::table("rain",
                        "list of {min, max, intensity}: rain in mm/h (a number or [[time, "
                        "intensity], ...]) on the zone's particles, ponding where they saturate "
                        "(the rest runs off: field runoff)",
                        "none")},
      "unsaturated flow as a field on the soil's particles (mixed-form Richards): water content, "
      "pressure head from a retention law, SPH divergence of k grad H");
  r.add(
      "immiscible",
      [](const Config& c, CouplingContext<D>& ctx) -> std::unique_ptr<Component<D>> {
        return make_immiscible_coupling<D>(c, ctx);
      },
      {ParamSpec::words("between", "the two fluid layers that meet: [water, air]")},
      "two fluids at an interface (water and air): the acoustic Riemann pressure and velocity "
      "across each pair, for a density ratio of 1000");
}

template void register_couplings<2>(CouplingRegistry<2>&);
template void register_couplings<3>(CouplingRegistry<3>&);

void register_seepage_laws(SeepageLawRegistry& r) {
  r.add(
      "darcy",
      [](const Config& c) -> std::unique_ptr<SeepageLaw> {
        auto p = c.params(DarcyLaw::parameters());
        return std::make_unique<DarcyLaw>(p["hydraulic_conductivity"]);
      },
      DarcyLaw::parameters(), "Darcy: i = q / k, the drag R = n^2 gamma_w (v_w - v_s) / k");
  r.add(
      "forchheimer",
      [](const Config& c) -> std::unique_ptr<SeepageLaw> {
        auto p = c.params(ForchheimerLaw::parameters());
        return std::make_unique<ForchheimerLaw>(p["hydraulic_conductivity"],
                                                p["inertial_coefficient"]);
      },
      ForchheimerLaw::parameters(), "Forchheimer: i = q / k + b q |q| with constant k and b");
  r.add(
      "ergun",
      [](const Config& c) -> std::unique_ptr<SeepageLaw> {
        auto p = c.params(ErgunLaw::parameters());
        return std::make_unique<ErgunLaw>(p["grain_diameter"], p["viscosity"]);
      },
      ErgunLaw::parameters(),
      "Ergun (1952): k and b from the porosity and grain diameter (150, 1.75)");
  r.add(
      "kozeny_carman",
      [](const Config& c) -> std::unique_ptr<SeepageLaw> {
        auto p = c.params(KozenyCarmanLaw::parameters());
        const bool grain = !std::isnan(p["grain_diameter"]);
        const bool scaled =
            !std::isnan(p["reference_conductivity"]) || !std::isnan(p["reference_porosity"]);
        if (grain == scaled)
          c.fail_here(
              "give grain_diameter, or reference_conductivity and reference_porosity (not both)");
        if (scaled &&
            (std::isnan(p["reference_conductivity"]) || std::isnan(p["reference_porosity"]) ||
             !(p["reference_porosity"] > 0.0) || !(p["reference_porosity"] < 1.0)))
          c.fail_here(
              "the scaled form needs reference_conductivity and a reference_porosity in "
              "(0, 1)");
        return std::make_unique<KozenyCarmanLaw>(p["grain_diameter"], p["viscosity"],
                                                 p["reference_conductivity"],
                                                 p["reference_porosity"]);
      },
      KozenyCarmanLaw::parameters(),
      "Kozeny-Carman: k of the current porosity, from the grain diameter (180) or scaled from "
      "k at a reference porosity");
}

}  // namespace geosph
