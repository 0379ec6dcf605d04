# expect: key 'phases.0.density': give either density (dry bulk) or porosity with grain_density, not both
name: bad
particles: {dx: 0.05}
time: {end: 0.1}
phases:
  - name: soil
    model: soil
    density: 1800
    porosity: 0.3
    grain_density: 2650
    law: {model: linear_elastic, young_modulus: 1.0e6, poisson_ratio: 0.3}
    blocks:
      - {min: [0, 0], max: [0.5, 0.25]}
