// What a boundary or a coupling needs to know of a layer carrying a full stress tensor (soil),
// without knowing which phase it is.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>

namespace geosph {

// A free-slip stress wall's velocity field: the mirror image of the soil's velocity beside it.
inline const std::string kSlipVelocity = "slip_velocity";

// How a stress wall holds the soil along its face: without limit (no slip: the wall at rest in
// the soil's velocity gradient), as a mirror (free slip: the wall's stress and velocity are the
// soil's reflected in the wall plane, so no shear traction acts on that plane), or by Coulomb
// friction (the shear traction on the wall plane at most tan(phi_wall) times the normal
// compression; where it is at that limit the soil slides).
struct WallContact {
  enum class Slip { no_slip, free_slip, frictional };
  Slip slip = Slip::no_slip;
  double friction_coefficient = 0.0;  // tan(phi_wall) of a frictional wall
};

// The mass of pore water per volume that a skeleton carries (theta rho_w), a field of its layer
// where a coupling puts the water's weight on it: a stress wall's overburden takes it too.
inline const std::string kCarriedWaterDensity = "carried_water_density";

class SolidLayer {
 public:
  virtual ~SolidLayer() = default;
  virtual std::size_t layer() const = 0;
  // A wall layer whose particles enter this layer's sums with the extrapolated stress.
  virtual void add_stress_wall(std::size_t layer, WallContact contact) = 0;
  // The law's friction angle in degrees (the default of a frictional wall); NaN where it has none.
  virtual double friction_angle() const = 0;
  // Its grains' density rho_s where the layer is a porous skeleton (0: no porosity given).
  virtual double grain_density() const = 0;
  // The density of the fluid in its pores, which buoys its initial effective stress.
  virtual void set_pore_fluid_density(double rho) = 0;
  // A fixed skeleton: it neither moves nor changes its stress (flow through it only).
  virtual bool rigid() const = 0;
  // Its total stress is its (effective) stress minus this scalar field times I, on its own
  // particles and on its walls' (Bishop's mean pore pressure of an unsaturated coupling): the
  // pair terms of its momentum take the total, so that the total stress vanishes at a free
  // surface (its artificial stress stays that of its own stress).
  virtual void set_pore_pressure_field(const std::string& field) = 0;
  // Its earth-pressure coefficient where it started from the geostatic state of its own
  // weight (NaN otherwise): a coupling that adds weight or a pore pressure adds its share.
  virtual double initial_k0() const { return std::nan(""); }
};

}  // namespace geosph
