// The seepage law of the soil-water coupling, chosen by name in a coupling's `law:`. From the
// local state of the soil (porosity; saturation later) it gives the resistance of the pores to
// the relative flow as the Forchheimer gradient i = q / k + b q |q| of the Darcy flux
// q = n (v_w - v_s): k the hydraulic conductivity, b the inertial coefficient (0 for Darcy).
// The coupling evaluates it per soil particle, a batch per call, into fields its pair loops read
// (no virtual call there).
#pragma once

#include <memory>
#include <span>

#include "core/config.hpp"
#include "core/registry.hpp"

namespace geosph {

struct SeepagePoints {
  std::span<const double> porosity;  // n of each soil point
  double fluid_density;              // rho_w, kg/m^3 (intrinsic)
};

struct SeepageResistance {
  std::span<double> conductivity;  // k, m/s
  std::span<double> inertial;      // b, s^2/m^2 (only where the law is inertial)
};

class SeepageLaw {
 public:
  virtual ~SeepageLaw() = default;
  virtual void resistance(const SeepagePoints& points, const SeepageResistance& out) const = 0;
  // Whether b can be other than 0: the pair loops carry the quadratic term only then.
  virtual bool inertial() const { return false; }
};

using SeepageLawRegistry = Registry<std::unique_ptr<SeepageLaw>, const Config&>;

// Fills the registry with the built-in laws (darcy, forchheimer, ergun).
void register_seepage_laws(SeepageLawRegistry& registry);

}  // namespace geosph
