# Darcy column (REFERENCES.md section 4), a permeameter in a U-tube: a saturated soil plug
# 0.2 m long (porosity 0.4, k = 0.01 m/s) rests on a screen (a wall that holds the soil and
# lets the water through) in the left leg, under free water standing 0.8 m high; below the
# screen the water connects under a partition to the right leg, whose free surface starts at
# 0.3 m. The head difference drives the water down through the plug. Scored on Darcy's law
# inside the plug: the flux q = n (v_w - v_s) against k times the hydraulic gradient read off two
# pore-pressure probes (head = p / gamma_w + z), and on q against k dh / L with dh the
# difference of the two free surfaces.
name: darcy_column
dimension: 2
description: Darcy permeameter, soil plug on a screen in the left leg of a U-tube
particles:
  dx: 0.01
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [0, -9.81]
time:
  end: 1.0
  cfl: 0.2
domain:
  min: [-0.1, -0.1]
  max: [0.4, 1.2]
output:
  frame_interval: 0.1
  probe_interval: 0.01
phases:
  - name: water
    model: water
    density: 1000
    eos: {model: tait, sound_speed: 40}
    viscosity: {alpha: 0.02}
    blocks:
      # Each block starts hydrostatic from its own top: head 0.8 m above the plug's bottom face,
      # 0.3 m below it.
      - {min: [0, 0.3], max: [0.1, 0.8]}
      - {min: [0, 0], max: [0.3, 0.3]}
  - name: soil
    model: soil
    grain_density: 2650
    porosity: 0.4
    law: {model: drucker_prager, young_modulus: 10.0e6, poisson_ratio: 0.3, cohesion: 0, friction_angle: 30}
    viscosity: {alpha: 0.1, beta: 0}
    initial_stress: {model: k0, water_table: 0.8}
    blocks:
      - {min: [0, 0.3], max: [0.1, 0.5]}
couplings:
  - model: seepage
    between: [soil, water]
    law: {model: darcy, hydraulic_conductivity: 0.01}
walls:
  # Legs and partition hold both layers (impermeable); the screen holds only the soil.
  - {name: left, holds: [water, soil], slip: free_slip, block: {min: [-0.04, 0.0], max: [0.0, 1.0], normal: [1, 0]}}
  # Water on both faces of the partition: no normal (it is thicker than the kernel support).
  - {name: partition, holds: [water, soil], slip: no_slip, block: {min: [0.1, 0.1], max: [0.2, 1.0]}}
  - {name: right, holds: [water], block: {min: [0.3, 0.0], max: [0.34, 1.0], normal: [-1, 0]}}
  - {name: base, holds: [water], block: {min: [-0.04, -0.04], max: [0.34, 0.0], normal: [0, 1]}}
  - {name: screen, holds: [soil], slip: no_slip, block: {min: [0.0, 0.26], max: [0.1, 0.3], normal: [0, 1]}}
probes:
  - {name: flux, model: darcy_flux, layer: water, min: [0.0, 0.33], max: [0.1, 0.47]}
  - {name: p_low, model: pressure, layer: water, at: [0.05, 0.35]}
  - {name: p_high, model: pressure, layer: water, at: [0.05, 0.45]}
  - {name: level_left, model: surface_height, layer: water, at: [0.05], band: 0.05}
  - {name: level_right, model: surface_height, layer: water, at: [0.25], band: 0.05}
  - {name: plug_top, model: surface_height, layer: soil, at: [0.05], band: 0.05}
