# Coupled soil-water performance case (docs/PERFORMANCE.md): a saturated soil bed 2 m wide x
# 0.5 m deep under 0.5 m of free water in a 2 m box with three rows of walls holding both
# layers; pore water and skeleton overlap and are coupled by Darcy seepage (the physics of
# cases/submerged_soil). Set dx from the command line: --set particles.dx=0.005 (40,000 soil
# + 80,000 water particles), 0.0025 (160,000 + 320,000), 0.00125 (640,000 + 1,280,000).
name: seepage_2d
dimension: 2
description: benchmark saturated soil bed under free water, soil-water seepage coupling
particles:
  dx: 0.005
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [0, -9.81]
time:
  end: 1.0
  cfl: 0.2
output:
  frame_interval: 0.1
  probe_interval: 0.01
phases:
  - name: water
    model: water
    density: 1000
    eos: {model: tait, sound_speed: 60}
    viscosity: {alpha: 0.02}
    blocks:
      - {min: [0, 0], max: [2, 1]}
  - name: soil
    model: soil
    grain_density: 2650
    porosity: 0.3
    law: {model: drucker_prager, young_modulus: 10.0e6, poisson_ratio: 0.3, cohesion: 0, friction_angle: 30}
    viscosity: {alpha: 0.1, beta: 0}
    initial_stress: {model: k0, water_table: 1.0}
    blocks:
      - {min: [0, 0], max: [2, 0.5]}
couplings:
  - model: seepage
    between: [soil, water]
    law: {model: darcy, hydraulic_conductivity: 1.0e-3}
walls:
  - {name: tank, holds: [water, soil], slip: no_slip, layers: 3, box: {min: [0, 0], max: [2, 1.2], open: [top]}}
probes:
  - {name: mudline, model: surface_height, layer: soil, at: [1.0], band: 0.05}
