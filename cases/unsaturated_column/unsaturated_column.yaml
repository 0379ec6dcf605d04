# An unsaturated soil column at rest, soil and pore water as two layers (the seepage coupling with
# a retention law): 0.5 m of soil whose pores water fills below the water table at 0.2 m and in
# part above it, where the suction is s = gamma_w (z - 0.2) and the saturation S = 1 - a s of the
# linear law (a = 0.981 per metre of suction head: S = 0.706 at the top). Rigid soil, so that the
# water alone is under test. Scored on the pore pressure against gamma_w (0.2 - z) over the whole
# column, the saturation against the law's, and the water kept (no drainage, no rise).
name: unsaturated_column
dimension: 2
particles: {dx: 0.02}
kernel: {model: cubic_spline, h_over_dx: 1.3}
gravity: [0, -9.81]
time: {end: 1.0, cfl: 0.2}
domain: {min: [-0.2, -0.2], max: [0.3, 0.7]}
output: {frame_interval: 0.1, probe_interval: 0.01}
phases:
  - name: water
    model: water
    density: 1000
    eos: {model: tait, sound_speed: 40}
    viscosity: {alpha: 0.02}
    blocks:
      - {min: [0, 0], max: [0.1, 0.5], head: 0.2}
  - name: soil
    model: soil
    grain_density: 2650
    porosity: 0.3
    rigid: true
    law: {model: linear_elastic, young_modulus: 10.0e6, poisson_ratio: 0.3}
    initial_stress: {model: none}
    blocks:
      - {min: [0, 0], max: [0.1, 0.5]}
couplings:
  - model: seepage
    between: [soil, water]
    law: {model: darcy, hydraulic_conductivity: 1.0e-3}
    retention: {model: linear, slope: 0.981}
walls:
  - {name: base, holds: [water, soil], slip: no_slip, block: {min: [-0.06, -0.06], max: [0.16, 0.0], normal: [0, 1]}}
  - {name: left, holds: [water, soil], slip: free_slip, block: {min: [-0.06, 0.0], max: [0.0, 0.56], normal: [1, 0]}}
  - {name: right, holds: [water, soil], slip: free_slip, block: {min: [0.1, 0.0], max: [0.16, 0.56], normal: [-1, 0]}}
probes:
  - {name: pore_pressure_error, model: hydrostatic_error, layer: water, surface: 0.2, density: 1000}
  - {name: water_volume, model: field_integral, layer: water, field: porosity}
  - {name: p_45, model: pressure, layer: water, at: [0.05, 0.45]}
  - {name: S_45, model: field_mean, layer: water, field: saturation, min: [0, 0.44], max: [0.1, 0.46]}
  - {name: p_05, model: pressure, layer: water, at: [0.05, 0.05]}
results:
  - {name: max_pore_pressure_error, model: maximum, probe: pore_pressure_error}
