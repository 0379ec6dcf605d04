// What a boundary or a coupling needs to know of a fluid layer, without knowing which phase it
// is (water now; pore air is the same code with another equation of state).
#pragma once

#include <cstddef>
#include <vector>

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
  virtual const std::vector<std::size_t>& dummy_walls() const = 0;
  // The intrinsic density at zero pressure (kg/m^3) and the sound speed there (m/s).
  virtual double reference_density() const = 0;
  virtual double reference_sound_speed() const = 0;
  // The pressure of an intrinsic density (its equation of state).
  virtual double pressure_for_density(double rho) const = 0;
  // Its pore form, in a porous solid: the particles carry the partial density n rho, the
  // equation of state takes the intrinsic rho / n, the pair forms use mixture volumes. The
  // coupling that makes it porous adds the layer's porosity field and keeps it.
  virtual void make_porous() = 0;
  // Its pore form under suction too (an unsaturated soil): the pressure is the equation of
  // state's plus the layer's capillary_pressure field, which the coupling adds and keeps; where a
  // particle's pressure is negative, the pressure force takes the difference form, so that a
  // uniform suction pulls nothing at the soil's surface (the sum form would pull the top row down
  // by p / (rho h)).
  virtual void hold_suction() = 0;
};

}  // namespace geosph
