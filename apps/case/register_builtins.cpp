#include "apps/case/case_builder.hpp"
#include "apps/case/registries.hpp"

namespace geosph {

template <int D>
void register_builtins(Registries<D>& r) {
  register_kernels<D>(r.kernels);
  register_time_schemes<D>(r.time_schemes);
  register_phases<D>(r.phases);
  register_couplings<D>(r.couplings);
  register_equations_of_state(r.eos);
  register_soil_models(r.soil_models);
  register_walls<D>(r.walls);
  register_loads<D>(r.loads);
  register_flow_boundaries<D>(r.boundaries);
  register_seepage_laws(r.seepage_laws);
  register_retention_laws(r.retention_laws);
  register_probes<D>(r.probes);
  register_results(r.results);
}

template void register_builtins<2>(Registries<2>&);
template void register_builtins<3>(Registries<3>&);

template <int D>
const Registries<D>& builtin_registries() {
  static const Registries<D> r = [] {
    Registries<D> x;
    register_builtins<D>(x);
    return x;
  }();
  return r;
}
template const Registries<2>& builtin_registries<2>();
template const Registries<3>& builtin_registries<3>();

}  // namespace geosph
