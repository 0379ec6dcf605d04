// What a boundary needs to know of a layer carrying a full stress tensor (soil), without
// knowing which phase it is.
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
};

}  // namespace geosph
