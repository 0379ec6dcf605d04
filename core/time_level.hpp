// One integrated (value, rate) pair of a layer, as a component declares it: the integrator steps
// every such pair with one scheme (core/integrator.hpp). x from v is every moving layer's drift;
// v from a and rho from drho are declared for every moving layer by the core.
#pragma once

#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "core/particles.hpp"

namespace geosph {

// How a value follows its rate: `leap` takes the scheme's second-order update (Verlet's leap
// over two steps, the symplectic midpoint); `forward` adds dt times the rate of each evaluation
// (a state that only grows, such as a plastic strain, must not oscillate with a leap).
enum class Advance { leap, forward };

struct TimeLevel {
  std::size_t layer;
  std::string value, rate;  // field names: "v", "rho" or a named field, "a", "drho" or named
  Advance advance = Advance::leap;
};

// The coming velocity update of the moving layers, v = base + step a. A component with a stiff
// rate (a drag) rewrites a so that this explicit update lands on its implicit solution.
template <int D>
struct VelocityUpdate {
  double step;
  std::vector<const std::vector<Vec<D>>*> base;  // by layer; null where the layer does not move
};

// The field a leap keeps of the value at the start of the step (the previous time level).
inline std::string previous_name(const std::string& value) {
  if (value == "v") return "velocity_previous";
  if (value == "rho") return "density_previous";
  return value + "_previous";
}

// A layer's field by name, of whichever type it has: looked up once per step, outside loops.
template <int D>
using FieldRef = std::variant<std::vector<double>*, std::vector<Vec<D>>*, std::vector<Mat3>*>;

template <int D>
FieldRef<D> field_named(ParticleSet<D>& L, const std::string& name) {
  if (name == "v") return &L.v;
  if (name == "a") return &L.a;
  if (name == "rho") return &L.rho;
  if (name == "drho") return &L.drho;
  if (L.has_scalar(name)) return &L.scalar(name);
  if (L.has_vector(name)) return &L.vector(name);
  if (L.has_tensor(name)) return &L.tensor(name);
  throw std::runtime_error("layer '" + L.name() + "' has no field '" + name +
                           "' to integrate (a checkpoint written by an older geosph or by "
                           "another case lacks it; start the run again)");
}

// Adds a field of the same type as `like` (the previous time level of a value).
template <int D>
void add_field_like(ParticleSet<D>& L, const std::string& name, const FieldRef<D>& like) {
  std::visit(
      [&](auto* f) {
        using F = std::remove_pointer_t<decltype(f)>;
        if constexpr (std::is_same_v<F, std::vector<double>>)
          L.add_scalar(name);
        else if constexpr (std::is_same_v<F, std::vector<Vec<D>>>)
          L.add_vector(name);
        else
          L.add_tensor(name);
      },
      like);
}

}  // namespace geosph
