// The drag law of the soil-water seepage coupling, chosen by name in couplings.seepage.model:
// the coefficients the coupling's pair loops use (no virtual call there).
#pragma once

#include "core/config.hpp"
#include "core/registry.hpp"

namespace geosph {

struct SeepageLaw {
  double hydraulic_conductivity = 1e-4;  // k, m/s: R = n^2 gamma_w (v_w - v_s) / k
};

using SeepageLawRegistry = Registry<SeepageLaw, const Config&>;

// Fills the registry with the built-in laws (darcy).
void register_seepage_laws(SeepageLawRegistry& registry);

}  // namespace geosph
