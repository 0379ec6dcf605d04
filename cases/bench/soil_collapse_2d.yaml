# Soil performance case (docs/PERFORMANCE.md): a Drucker-Prager column 1 m wide x 0.5 m high
# (a = 0.5) at the left of a 2 m x 1 m box with three rows of no-slip stress walls, released
# at t = 0; the column-collapse material and numerics of cases/column_collapse. Set dx from the
# command line: --set particles.dx=0.0025 (80,000 soil particles), 0.00070721 (1/1414: 999,698).
name: soil_collapse_2d
dimension: 2
description: benchmark granular collapse, 1 m x 0.5 m column in a 2 m x 1 m box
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
  - name: soil
    model: soil
    density: 2650
    law: {model: drucker_prager, young_modulus: 0.84e6, poisson_ratio: 0.3, cohesion: 0, friction_angle: 19.8}
    viscosity: {alpha: 0.1, beta: 0}
    artificial_stress: {epsilon: 0.5, exponent: 2.55}
    initial_stress: {model: k0}
    blocks:
      - {min: [0, 0], max: [1, 0.5]}
walls:
  - {name: tank, holds: [soil], slip: no_slip, layers: 3, box: {min: [0, 0], max: [2, 1], open: [top]}}
probes:
  - {name: runout, model: furthest_particle, layer: soil, axis: x, origin: 0}
