// The few-particle case of the seepage-coupling tests: a 1 m square of soil (n = 0.4) and pore
// water on the same points (dx = 0.1), the water moving through the soil at rest.
#pragma once

#include <string>

namespace geosph::testing_support {

// coupling: the seepage coupling's keys after `between` (its law at least), e.g.
// "law: {model: darcy, hydraulic_conductivity: 1.0e-3}"; velocity: the water's, "[vx, vy]".
inline std::string seepage_lattice_case(const std::string& coupling,
                                        const std::string& velocity = "[0.01, 0]") {
  return R"(name: lattice
particles: {dx: 0.1}
gravity: [0, -9.81]
time: {end: 0.1}
phases:
  - {name: water, model: water, eos: {model: tait, sound_speed: 20},
     blocks: [{min: [0, 0], max: [1, 1], velocity: )" +
         velocity + R"(}]}
  - {name: soil, model: soil, grain_density: 2650, porosity: 0.4,
     law: {model: linear_elastic, young_modulus: 1.0e7}, initial_stress: {model: none},
     blocks: [{min: [0, 0], max: [1, 1]}]}
couplings:
  - {model: seepage, between: [soil, water], )" +
         coupling + "}\n";
}

}  // namespace geosph::testing_support
