// What a boundary needs to know of a fluid layer it holds, without knowing which phase it is.
#pragma once

#include <cstddef>

namespace geosph {

struct RepulsiveWall {
  std::size_t layer;
  double strength;  // D in Monaghan (1994), m^2/s^2
  double cutoff;    // r0, m
};

class FluidLayer {
 public:
  virtual ~FluidLayer() = default;
  virtual std::size_t layer() const = 0;
  virtual double density_for_pressure(double p) const = 0;
  // Wall layers whose particles enter this fluid's SPH sums (dummy) or push it (repulsive).
  virtual void add_dummy_wall(std::size_t layer) = 0;
  virtual void add_repulsive_wall(const RepulsiveWall& wall) = 0;
};

}  // namespace geosph
