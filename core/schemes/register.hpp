// Time schemes by name (`time.scheme`); each entry reads its own keys of the case's `time:`.
#pragma once

#include <memory>

#include "core/config.hpp"
#include "core/integrator.hpp"
#include "core/registry.hpp"
#include "core/schemes/symplectic.hpp"
#include "core/schemes/verlet.hpp"

namespace geosph {

template <int D>
using TimeSchemeRegistry = Registry<std::unique_ptr<TimeScheme<D>>, const Config&>;

template <int D>
void register_time_schemes(TimeSchemeRegistry<D>& r) {
  r.add(
      "verlet",
      [](const Config& c) -> std::unique_ptr<TimeScheme<D>> {
        // Steps between the Euler steps that couple the two Verlet sequences (1: Euler).
        return std::make_unique<VerletScheme<D>>(
            c.integer("verlet_reset", 40, Range::closed(1, 1e6)));
      },
      {ParamSpec("verlet_reset", "steps", 40, 1, 1e6,
                 "steps between the Euler steps that couple the two Verlet sequences")},
      "Verlet (DualSPHysics): one rate evaluation per step");
  r.add(
      "symplectic",
      [](const Config&) -> std::unique_ptr<TimeScheme<D>> {
        return std::make_unique<SymplecticScheme<D>>();
      },
      {}, "symplectic position Verlet: two rate evaluations per step, second order");
}

}  // namespace geosph
