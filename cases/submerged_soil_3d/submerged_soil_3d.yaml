# Submerged soil at rest in 3D: the 3D counterpart of cases/submerged_soil (REFERENCES.md
# section 4), a saturated soil bed 0.3 m deep under 0.15 m of free water in a 0.3 m x 0.3 m tank
# whose walls hold both layers; scored on p_w = gamma_w (d + h_water), sigma'_v = -gamma' d,
# gamma' = (1 - n)(rho_s - rho_w) g = 11.33 kN/m^3, and a still mudline.
name: submerged_soil_3d
dimension: 3
description: saturated soil bed under free water at rest in a 3D tank, soil-water seepage coupling
particles:
  dx: 0.0375
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [0, 0, -9.81]
time:
  end: 1.0
  cfl: 0.2
domain:
  min: [-0.3, -0.3, -0.3]
  max: [0.6, 0.6, 0.9]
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
      - {min: [0, 0, 0], max: [0.3, 0.3, 0.45]}
  - name: soil
    model: soil
    grain_density: 2650
    porosity: 0.3
    law: {model: drucker_prager, young_modulus: 10.0e6, poisson_ratio: 0.3, cohesion: 0, friction_angle: 30}
    viscosity: {alpha: 0.1, beta: 0}
    initial_stress: {model: k0, water_table: 0.45}
    blocks:
      - {min: [0, 0, 0], max: [0.3, 0.3, 0.3]}
couplings:
  - model: seepage
    between: [soil, water]
    law: {model: darcy, hydraulic_conductivity: 1.0e-3}
walls:
  - {name: tank, holds: [water, soil], slip: no_slip, layers: 3, box: {min: [0, 0, 0], max: [0.3, 0.3, 0.6], open: [top]}}
probes:
  - {name: pore_pressure_error, model: hydrostatic_error, layer: water, surface: 0.45, density: 1000}
  - {name: sigma_v_error, model: geostatic_error, layer: soil, surface: 0.3, density: 1155, k0: 0.4286, component: vertical}
  - {name: mudline, model: surface_height, layer: soil, at: [0.15, 0.15], band: 0.1}
results:
  - {name: max_pore_pressure_error, model: maximum, probe: pore_pressure_error}
  - {name: max_sigma_v_error, model: maximum, probe: sigma_v_error}
