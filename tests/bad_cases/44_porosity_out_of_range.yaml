# expect: key 'phases.0.porosity': expected a number in (0, 1), got 1.2
name: bad
particles: {dx: 0.05}
time: {end: 0.1}
phases:
  - name: soil
    model: soil
    porosity: 1.2
    grain_density: 2650
    law: {model: linear_elastic, young_modulus: 1.0e6, poisson_ratio: 0.3}
    blocks:
      - {min: [0, 0], max: [0.5, 0.25]}
