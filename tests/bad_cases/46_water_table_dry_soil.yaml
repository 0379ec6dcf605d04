# expect: key 'phases.0.initial_stress.water_table': needs a soil with porosity and grain_density (a saturated case)
name: bad
particles: {dx: 0.05}
time: {end: 0.1}
phases:
  - name: soil
    model: soil
    density: 1800
    law: {model: linear_elastic, young_modulus: 1.0e6, poisson_ratio: 0.3}
    initial_stress: {model: k0, water_table: 0.2}
    blocks:
      - {min: [0, 0], max: [0.5, 0.25]}
