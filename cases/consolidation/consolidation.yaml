# Terzaghi 1D consolidation (REFERENCES.md section 4, the Morikawa & Asai 2022 set): a saturated
# elastic soil column 1 m high and 0.06 m wide, drained at the top, on an impermeable base
# between frictionless walls, loaded at t = 0 by a 10 kPa surface traction that the pore water
# first carries (p_w = 10 kPa, sigma' = 0). No gravity (the drag keeps gamma_w). n = 0.3,
# k = 1e-3 m/s, E = 10 MPa, nu = 0.3: E_oed = 13.46 MPa, cv = k E_oed / gamma_w = 1.372 m^2/s, and
# with the pore water's stiffness (c0 = 450 m/s, K_w = 2.03e8 Pa) the model's
# cv* = k / (gamma_w (1 / E_oed + n / K_w)) = 1.345 m^2/s. Tv = 1 at t = 0.74 s.
name: consolidation
dimension: 2
description: Terzaghi consolidation of a soil column under a surface load, top drained
particles:
  dx: 0.01
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [0, 0]
time:
  end: 0.7
  cfl: 0.2
domain:
  min: [-0.1, -0.1]
  max: [0.2, 1.3]
output:
  frame_interval: 0.05
  probe_interval: 0.005
phases:
  - name: water
    model: water
    density: 1000
    eos: {model: tait, sound_speed: 450}
    viscosity: {alpha: 0.02}
    initial_pressure: none
    blocks:
      # The pore water carries the load at the start; free water above drains the top.
      - {min: [0, 0], max: [0.06, 1.0], pressure: 10000}
      - {min: [0, 1.0], max: [0.06, 1.06]}
  - name: soil
    model: soil
    grain_density: 2650
    porosity: 0.3
    law: {model: linear_elastic, young_modulus: 10.0e6, poisson_ratio: 0.3}
    viscosity: {alpha: 0.1, beta: 0}
    # Nothing is in tension here; at zero effective stress the artificial stress grows a
    # spurious mode of alternating rows (docs/VALIDATION.md), so it is off.
    artificial_stress: {epsilon: 0}
    initial_stress: {model: none}
    blocks:
      - {min: [0, 0], max: [0.06, 1.0]}
couplings:
  - model: seepage
    between: [soil, water]
    law: {model: darcy, hydraulic_conductivity: 1.0e-3}
walls:
  # Frictionless sides that hold the soil end at its surface: wall rows beside the free water
  # would carry the loaded top's stress above the surface and push the soil's top rows down
  # (about 10 % more stress in the column, docs/VALIDATION.md); above it they hold the water only.
  - {name: base, holds: [water, soil], slip: no_slip, block: {min: [-0.06, -0.06], max: [0.12, 0.0], normal: [0, 1]}}
  - {name: left, holds: [water, soil], slip: free_slip, block: {min: [-0.06, 0.0], max: [0.0, 1.0], normal: [1, 0]}}
  - {name: right, holds: [water, soil], slip: free_slip, block: {min: [0.06, 0.0], max: [0.12, 1.0], normal: [-1, 0]}}
  - {name: left_top, holds: [water], block: {min: [-0.06, 1.0], max: [0.0, 1.12], normal: [1, 0]}}
  - {name: right_top, holds: [water], block: {min: [0.06, 1.0], max: [0.12, 1.12], normal: [-1, 0]}}
loads:
  - {name: surcharge, model: surface_traction, layer: soil, face: {min: [0, 1.0], max: [0.06, 1.0]}, traction: [0, -10000]}
probes:
  - {name: settlement, model: displacement, layer: soil, at: [0.03, 1.0]}
  - {name: p_z010, model: pressure, layer: water, at: [0.03, 0.9]}
  - {name: p_z025, model: pressure, layer: water, at: [0.03, 0.75]}
  - {name: p_z050, model: pressure, layer: water, at: [0.03, 0.5]}
  - {name: p_z075, model: pressure, layer: water, at: [0.03, 0.25]}
  - {name: p_z100, model: pressure, layer: water, at: [0.03, 0.005]}
  # sigma'_v - p_w = -q below the loaded row (the surface row carries the traction itself)
  - {name: total_stress_error, model: total_stress_error, layer: soil, target: -10000, max: [0.06, 0.98]}
  # U = 1 - mean / u0 by the pore pressure (the settlement gives it too)
  - {name: mean_pore_pressure, model: field_mean, layer: soil, field: pore_pressure}
