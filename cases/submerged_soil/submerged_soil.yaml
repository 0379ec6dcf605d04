# Submerged soil at rest (REFERENCES.md section 4): a saturated soil column 0.6 m deep under
# 0.4 m of free water, soil and pore water as two overlapping layers coupled by Darcy seepage.
# Porosity 0.3, grains 2650 kg/m^3: gamma' = (1 - n)(rho_s - rho_w) g = 11.33 kN/m^3.
# Scored on sigma'_v = -gamma' d (d below the mudline; sigma'_h = K0 sigma'_v, K0 = nu/(1 - nu)),
# p_w = gamma_w (d + h_water), zero effective stress at the mudline; started from that state.
name: submerged_soil
dimension: 2
description: saturated soil column under free water at rest, soil-water seepage coupling
particles:
  dx: 0.02
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [0, -9.81]
time:
  end: 1.0
  cfl: 0.2
domain:
  min: [-0.2, -0.2]
  max: [0.4, 1.4]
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
      - {min: [0, 0], max: [0.2, 1.0]}
  - name: soil
    model: soil
    grain_density: 2650
    porosity: 0.3
    law: {model: drucker_prager, young_modulus: 10.0e6, poisson_ratio: 0.3, cohesion: 0, friction_angle: 30}
    viscosity: {alpha: 0.1, beta: 0}
    initial_stress: {model: k0, water_table: 1.0}
    blocks:
      - {min: [0, 0], max: [0.2, 0.6]}
couplings:
  - model: seepage
    between: [soil, water]
    law: {model: darcy, hydraulic_conductivity: 1.0e-3}
walls:
  # 0.12 m thick (at least 2h at every dx used); each holds the soil and the water.
  - {name: base, holds: [water, soil], slip: no_slip, block: {min: [-0.12, -0.12], max: [0.32, 0.0], normal: [0, 1]}}
  - {name: left, holds: [water, soil], slip: free_slip, block: {min: [-0.12, 0.0], max: [0.0, 1.2], normal: [1, 0]}}
  - {name: right, holds: [water, soil], slip: free_slip, block: {min: [0.2, 0.0], max: [0.32, 1.2], normal: [-1, 0]}}
probes:
  - {name: pore_pressure_error, model: hydrostatic_error, layer: water, surface: 1.0, density: 1000}
  - {name: sigma_v_error, model: geostatic_error, layer: soil, surface: 0.6, density: 1155, k0: 0.4286, component: vertical}
  - {name: sigma_h_error, model: geostatic_error, layer: soil, surface: 0.6, density: 1155, k0: 0.4286, component: horizontal}
  - {name: mudline, model: surface_height, layer: soil, at: [0.1], band: 0.05}
  - {name: water_level, model: surface_height, layer: water, at: [0.1], band: 0.05}
  - {name: base_pressure, model: pressure, layer: water, at: [0.1, 0.02]}
results:
  - {name: max_pore_pressure_error, model: maximum, probe: pore_pressure_error}
  - {name: max_sigma_v_error, model: maximum, probe: sigma_v_error}
  - {name: max_sigma_h_error, model: maximum, probe: sigma_h_error}
