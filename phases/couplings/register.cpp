#include "phases/couplings/coupling_model.hpp"
#include "phases/couplings/seepage_config.hpp"

namespace geosph {

template <int D>
void register_couplings(CouplingRegistry<D>& r) {
  r.add(
      "seepage",
      [](const Config& c, CouplingContext<D>& ctx) -> std::unique_ptr<Component<D>> {
        return make_seepage_coupling<D>(c, ctx);
      },
      {{"between", "-", 0, 0, 0, "[soil layer, water layer]", false, "required"},
       {"law", "-", 0, 0, 0, "a seepage law {model: darcy, ...}", false, "required"}},
      "saturated soil and pore water as overlapping layers: porosity, pore pressure, buoyancy, "
      "implicit drag from a seepage law");
}

template void register_couplings<2>(CouplingRegistry<2>&);
template void register_couplings<3>(CouplingRegistry<3>&);

void register_seepage_laws(SeepageLawRegistry& r) {
  const std::vector<ParamSpec> darcy{
      {"hydraulic_conductivity", "m/s", NAN, 0.0, 1e300, "k of the soil (saturated)", true}};
  r.add(
      "darcy",
      [darcy](const Config& c) {
        auto p = c.params(darcy);
        return SeepageLaw{p["hydraulic_conductivity"]};
      },
      darcy, "Darcy drag R = n^2 gamma_w (v_w - v_s) / k between soil and pore water");
}

}  // namespace geosph
