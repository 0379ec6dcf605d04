# Infinite slope with a rising water table (REFERENCES 5, slope-parallel seepage, one unit
# weight): FS = c' / (gamma z sin b cos b) + (1 - r gamma_w / gamma) tan(phi') / tan(b), r the
# table's height above the slip plane over z. b = 30 deg, phi' = 35 deg, c' = 0, gamma = 20
# kN/m^3 (saturated, above the table too: a soil saturated up to its air entry of 2 m of head),
# z = 1 m vertical (0.866 m normal to the slope): FS = 1.213 dry, 1 at r = 0.358. The strip of
# infinite_slope.yaml at this angle (ten rows, periodic along x, gravity tilted by b), its water
# by the richards coupling: the table starts at the base (pressure head 0 there, hydrostatic
# normal to the slope) and rises as the base's face pressure head follows a table, r d cos b, r
# from 0 to 1 over 10 h. Hydraulic time runs 1000 times faster than the mechanics' (k_sat times
# 1000; the table's times over 1000): the slope must start to slide when FS crosses 1, at r =
# 0.358 (3.58 h).
name: infinite_slope_water_table
dimension: 2
description: infinite slope, a water table rising from its base, periodic strip
particles:
  dx: 0.0866025  # ten rows over the layer's depth normal to the slope, z cos b = 0.866025 m
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [4.905, -8.495709]  # 9.81 m/s^2 tilted by b = 30 deg
time:
  end: 20.0  # 5.6 h at the time scale of 1000 (r = 0.556)
  cfl: 0.2
domain:
  min: [0, -0.4]
  max: [0.866025, 1.3]  # the period along x: ten spacings
  periodic: [x]
output:
  frame_interval: 1.0
  probe_interval: 0.05
phases:
  - name: soil
    model: soil
    porosity: 0.4
    grain_density: 2731.23  # dry 1638.74 kg/m^3; saturated gamma = 20 kN/m^3
    law: {model: drucker_prager, young_modulus: 2.0e7, poisson_ratio: 0.3, cohesion: 0, friction_angle: 35,
          dilatancy_angle: 35}
    viscosity: {alpha: 0.1, beta: 0}
    artificial_stress: {epsilon: 0.5, exponent: 2.55}
    damping: {coefficient: 0.02, until: 1.0e6}  # quasi-static: damped all through
    initial_stress: {model: k0, k0: 2.0}
    blocks:
      - {min: [0, 0], max: [0.866025, 0.866025]}
couplings:
  - model: richards
    between: [soil]
    retention: {model: brooks_corey, air_entry_head: 2.0, lambda: 1, residual_saturation: 0}
    hydraulic_conductivity: 1.0e-2  # 1e-5 m/s times the time scale
    specific_storage: 1.0e-2
    # height: normal to the slope times cos b (the base at 0)
    initial_pressure_head: [[0, 0], [0.75, -0.75]]
    # r d cos b = 0.75 r m, r from 0 to 1 over 10 h (36 s at the time scale)
    faces: [{wall: base, pressure_head: [[0, 0], [36, 0.75]]}]
walls:
  # 3 rows: the kernel support 2h = 2.6 dx.
  - {name: base, holds: [soil], slip: no_slip, block: {min: [0, -0.2598075], max: [0.866025, 0], normal: [0, 1]}}
probes:
  - {name: surface_displacement, model: displacement, layer: soil, at: [0.38971, 0.822724]}
  - {name: base_mean_pore_pressure, model: field_mean, layer: soil, field: mean_pore_pressure, min: [-1, 0], max: [2, 0.0866025]}
  - {name: base_pressure_head, model: field_mean, layer: soil, field: pressure_head, min: [-1, 0], max: [2, 0.0866025]}
  - {name: stored_water, model: field_integral, layer: soil, field: water_content, per_area: 0.866025}
results:
  - {name: time_to_failure, model: first_time, probe: surface_displacement, reaches: 0.05, scale: 1000}
