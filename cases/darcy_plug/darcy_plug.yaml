# Darcy plug with held heads (REFERENCES.md section 4; issue: the coupling away from the shipped
# parameters): the permeameter of cases/darcy_column, but each leg's level held by a reservoir,
# so the flow through the plug is steady. A saturated soil plug 0.2 m long (porosity 0.4) rests
# on a screen in the left leg of a U-tube; the left level is held at 0.9 m, the right one at
# 0.9 - 0.2 i, so the hydraulic gradient across the plug is i (0.5 here; the legs lose little).
# The water starts from the steady head field: 0.9 m above the plug, the right leg's level below
# it, falling linearly through the plug. Scored on the head profile (each third of the plug
# loses a third of the head) and on the volume-weighted flux q against k i, i the head lost
# between the free water above and below the plug over its length.
name: darcy_plug
dimension: 2
description: Darcy plug between two held heads, steady downward flow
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
  max: [0.4, 1.3]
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
      - {min: [0, 0], max: [0.3, 0.1], head: 0.8}             # under the partition
      - {min: [0, 0.1], max: [0.1, 0.3], head: 0.8}           # below the plug
      - {min: [0.2, 0.1], max: [0.3, 0.8]}                    # the right leg, up to its level
      - {min: [0, 0.3], max: [0.1, 0.5], head: [[0.3, 0.8], [0.5, 0.9]]}  # the plug's pores
      - {min: [0, 0.5], max: [0.1, 0.9]}                      # above the plug
  - name: soil
    model: soil
    grain_density: 2650
    porosity: 0.4
    law: {model: linear_elastic, young_modulus: 10.0e6, poisson_ratio: 0.3}
    viscosity: {alpha: 0.1, beta: 0}
    # No artificial stress: the plug stays elastic and in compression but for a few particles
    # beside the no-slip partition, where Gray's term, repulsive only in tension, ran away (at
    # dx = 0.01 half the plug was in tension within 0.05 s; docs/VALIDATION.md, Darcy plug).
    artificial_stress: {epsilon: 0}
    initial_stress: {model: k0, water_table: 0.9}
    blocks:
      - {min: [0, 0.3], max: [0.1, 0.5]}
couplings:
  - model: seepage
    between: [soil, water]
    law: {model: darcy, hydraulic_conductivity: 0.001}
walls:
  # Refined along their faces (rows dx / 2 apart there): the water slides along the walls, and a
  # row at the fluid's own spacing would put a lattice error of 2 p_i sum V grad W into the legs'
  # pressure that changes as the water moves (docs/VALIDATION.md, Darcy plug).
  - {name: left, holds: [water, soil], slip: free_slip, refinement: 2, block: {min: [-0.04, 0.0], max: [0.0, 1.2], normal: [1, 0]}}
  # The partition faces three ways: the legs beside it and the water under it.
  - {name: partition_under, holds: [water, soil], slip: no_slip, refinement: 2, block: {min: [0.1, 0.1], max: [0.2, 0.14], normal: [0, -1]}}
  - {name: partition_left, holds: [water, soil], slip: no_slip, refinement: 2, block: {min: [0.1, 0.14], max: [0.14, 1.2], normal: [-1, 0]}}
  - {name: partition_right, holds: [water], refinement: 2, block: {min: [0.14, 0.14], max: [0.2, 1.2], normal: [1, 0]}}
  - {name: right, holds: [water], refinement: 2, block: {min: [0.3, 0.0], max: [0.34, 1.2], normal: [-1, 0]}}
  - {name: base, holds: [water], refinement: 2, block: {min: [-0.04, -0.04], max: [0.34, 0.0], normal: [0, 1]}}
  - {name: screen, holds: [soil], slip: no_slip, block: {min: [0.0, 0.26], max: [0.1, 0.3], normal: [0, 1]}}
boundaries:
  - {name: upstream, model: reservoir, layer: water, zone: {min: [0, 0.55], max: [0.1, 1.2]}, level: 0.9}
  - {name: downstream, model: reservoir, layer: water, zone: {min: [0.2, 0.1], max: [0.3, 1.2]}, level: 0.8}
probes:
  # Heads (p / gamma_w + z) 0.1 m above and below the plug, beyond twice the kernel's reach of its
  # faces at dx <= 0.02 (the probe's own support included), so that the whole plug's resistance
  # lies between them, and at its thirds.
  - {name: flux, model: darcy_flux, layer: water, relative_to: soil, min: [0.0, 0.31], max: [0.1, 0.49]}
  - {name: p_below, model: pressure, layer: water, at: [0.05, 0.2]}
  - {name: p_third, model: pressure, layer: water, at: [0.05, 0.36667]}
  - {name: p_two_thirds, model: pressure, layer: water, at: [0.05, 0.43333]}
  - {name: p_above, model: pressure, layer: water, at: [0.05, 0.6]}
  - {name: level_left, model: surface_height, layer: water, at: [0.05], band: 0.05}
  - {name: level_right, model: surface_height, layer: water, at: [0.25], band: 0.05}
  - {name: plug_top, model: surface_height, layer: soil, at: [0.05], band: 0.05}
