// What a boundary or a coupling needs to know of a layer carrying a full stress tensor (soil),
// without knowing which phase it is.
#pragma once

#include <cstddef>

namespace geosph {

class SolidLayer {
 public:
  virtual ~SolidLayer() = default;
  virtual std::size_t layer() const = 0;
  // A wall layer whose particles enter this layer's sums with the extrapolated stress;
  // free slip keeps the tangential velocity of the soil particle at the wall.
  virtual void add_stress_wall(std::size_t layer, bool free_slip) = 0;
  // Its grains' density rho_s where the layer is a porous skeleton (0: no porosity given).
  virtual double grain_density() const = 0;
  // The density of the fluid in its pores, which buoys its initial effective stress.
  virtual void set_pore_fluid_density(double rho) = 0;
};

}  // namespace geosph
