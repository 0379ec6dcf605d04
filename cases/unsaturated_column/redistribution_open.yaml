# The closed column of redistribution.yaml with its soil's surface open (no top wall): the water
# under suction must stay in the soil without a wall above it. Against the same 1D Richards
# solve (its top closed, no flux: what the surface must give); docs/VALIDATION.md.
name: redistribution_open
dimension: 2
particles: {dx: 0.02}
kernel: {model: cubic_spline, h_over_dx: 1.3}
gravity: [0, -9.81]
time: {end: 3.0, cfl: 0.2}
domain: {min: [-0.2, -0.2], max: [0.3, 0.7]}
output: {frame_interval: 0.5, probe_interval: 0.05}
phases:
  - name: water
    model: water
    density: 1000
    eos: {model: tait, sound_speed: 40}
    viscosity: {alpha: 0.02}
    initial_pressure: none
    blocks:
      - {min: [0, 0], max: [0.1, 0.5], pressure: -1962}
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
    law: {model: darcy, hydraulic_conductivity: 1.0e-2}
    retention: {model: linear, slope: 0.981}
walls:
  - {name: base, holds: [water, soil], slip: no_slip, block: {min: [-0.06, -0.06], max: [0.16, 0.0], normal: [0, 1]}}
  - {name: left, holds: [water, soil], slip: free_slip, block: {min: [-0.06, 0.0], max: [0.0, 0.56], normal: [1, 0]}}
  - {name: right, holds: [water, soil], slip: free_slip, block: {min: [0.1, 0.0], max: [0.16, 0.56], normal: [-1, 0]}}
probes:
  - {name: water_outside_soil, model: outside_count, layer: water, min: [0, 0], max: [0.1, 0.5], margin_spacings: 1}
  - {name: water_volume, model: field_integral, layer: water, field: porosity}
  - {name: S_0, model: field_mean, layer: water, field: saturation, min: [0, 0.0], max: [0.1, 0.1]}
  - {name: S_1, model: field_mean, layer: water, field: saturation, min: [0, 0.1], max: [0.1, 0.2]}
  - {name: S_2, model: field_mean, layer: water, field: saturation, min: [0, 0.2], max: [0.1, 0.3]}
  - {name: S_3, model: field_mean, layer: water, field: saturation, min: [0, 0.3], max: [0.1, 0.4]}
  - {name: S_4, model: field_mean, layer: water, field: saturation, min: [0, 0.4], max: [0.1, 0.5]}
  - {name: p_05, model: pressure, layer: water, at: [0.05, 0.05]}
  - {name: p_15, model: pressure, layer: water, at: [0.05, 0.15]}
  - {name: p_25, model: pressure, layer: water, at: [0.05, 0.25]}
  - {name: p_35, model: pressure, layer: water, at: [0.05, 0.35]}
  - {name: p_45, model: pressure, layer: water, at: [0.05, 0.45]}
