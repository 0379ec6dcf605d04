# Dry slope factor of safety by strength reduction (REFERENCES.md section 3; Griffiths & Lane
# 1999, example 1): H = 10 m, slope 2:1 (26.57 deg), c' = 10 kPa, phi' = 20 deg, psi = 0,
# gamma = 20 kN/m^3, E = 1e5 kPa, nu = 0.3, no foundation layer, fixed base, roller at the back.
# FOS = 1.4 by finite elements, 1.38 by Bishop & Morgenstern; target 1.35 <= FOS <= 1.45.
# Each factor SRF runs the case with c / SRF and tan(phi) / SRF from the K0 state under damping
# (dynamic relaxation); FOS is the first SRF whose crest displacement keeps growing.
name: slope_dry
dimension: 2
description: dry slope, Griffiths and Lane (1999) example 1, strength reduction
particles:
  dx: 0.5
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [0, -9.81]
time:
  end: 6.0
  cfl: 0.2
domain:
  min: [-15, -5]
  max: [45, 15]
output:
  frame_interval: 1.0
  probe_interval: 0.05
phases:
  - name: soil
    model: soil
    density: 2038.7  # gamma / g = 20 kN/m^3 / 9.81 m/s^2
    law: {model: drucker_prager, young_modulus: 1.0e8, poisson_ratio: 0.3, cohesion: 10.0e3, friction_angle: 20,
          dilatancy_angle: 0}
    viscosity: {alpha: 0.1, beta: 0}
    artificial_stress: {epsilon: 0.5, exponent: 2.55}
    damping: {coefficient: 0.02, until: 1.0e6}  # quasi-static: damped all through
    initial_stress: {model: k0}
    blocks:
      # toe at x = 0, crest from x = 20 to the back at x = 35
      - {min: [0, 0], max: [35, 10], surface: [[0, 0], [20, 10], [35, 10]]}
walls:
  # 3 m thick: at least the kernel support 2h for dx <= 1.15 m.
  - {name: base, holds: [soil], slip: no_slip, block: {min: [-12, -3], max: [38, 0], normal: [0, 1]}}
  - {name: back, holds: [soil], slip: free_slip, block: {min: [35, 0], max: [38, 12], normal: [-1, 0]}}
probes:
  - {name: crest_displacement, model: displacement, layer: soil, at: [20, 10]}
  - {name: toe_displacement, model: displacement, layer: soil, at: [0.5, 0.5]}
  - {name: max_displacement, model: displacement, layer: soil}
  - {name: toe_plastic_strain, model: field_maximum, layer: soil, field: plastic_strain, min: [-1, 0], max: [3, 2]}
  - {name: max_plastic_strain, model: field_maximum, layer: soil, field: plastic_strain}
strength_reduction:
  factors: {from: 1.0, to: 2.0, step: 0.05}
  probe: crest_displacement
  growth_limit: 0.01  # m over the last quarter of the run
