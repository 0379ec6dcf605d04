#include "phases/couplings/seepage_law.hpp"

namespace geosph {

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
