# expect: key 'couplings.0.law.model': unknown seepage model 'darcey' (did you mean 'darcy'?); valid: darcy, ergun, forchheimer
name: bad
particles: {dx: 0.05}
time: {end: 0.1}
phases:
  - name: water
    model: water
    eos: {model: tait, sound_speed: 20}
    blocks:
      - {min: [0, 0], max: [0.5, 0.5]}
  - name: soil
    model: soil
    porosity: 0.3
    grain_density: 2650
    law: {model: linear_elastic, young_modulus: 1.0e6, poisson_ratio: 0.3}
    blocks:
      - {min: [0, 0], max: [0.5, 0.25]}
couplings:
  - model: seepage
    between: [soil, water]
    law: {model: darcey, hydraulic_conductivity: 1.0e-3}
