# Critical hydraulic gradient (REFERENCES.md section 4; issue 12): upward flow through a sand bed
# (Gs = 2.65, n = 0.35: i_c = (Gs - 1)(1 - n) = 1.0725). The U-tube of cases/darcy_plug turned
# round: the bed, 0.2 m thick, rests on a screen in the left leg; the level above it is held at
# 0.9 m, and the right leg's level, held too, rises from 1.0 m (i = 0.5) to 1.18 m (i = 1.4) over
# 4 s, slowly against the bed's consolidation time L^2 / cv* (about 0.1 s here), so the onset is
# quasi-static. The bed's side walls are free-slip: nothing but its weight holds it down. Scored
# on the gradient across the bed (heads 0.1 m beyond its faces) when its surface has risen 2 mm
# above where it stood, against i_c within 10 %.
name: critical_gradient
dimension: 2
description: sand bed lifted by upward seepage, the head below raised slowly
particles:
  dx: 0.01
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [0, -9.81]
time:
  end: 4.0
  cfl: 0.2
domain:
  min: [-0.1, -0.1]
  max: [0.4, 1.4]
output:
  frame_interval: 0.2
  probe_interval: 0.01
phases:
  - name: water
    model: water
    density: 1000
    eos: {model: tait, sound_speed: 40}
    viscosity: {alpha: 0.02}
    blocks:
      - {min: [0, 0], max: [0.3, 0.1], head: 1.0}             # under the partition
      - {min: [0, 0.1], max: [0.1, 0.3], head: 1.0}           # below the bed
      - {min: [0.2, 0.1], max: [0.3, 1.0]}                    # the right leg, up to its level
      - {min: [0, 0.3], max: [0.1, 0.5], head: [[0.3, 1.0], [0.5, 0.9]]}  # the bed's pores
      - {min: [0, 0.5], max: [0.1, 0.9]}                      # above the bed
  - name: soil
    model: soil
    grain_density: 2650
    porosity: 0.35
    law: {model: drucker_prager, young_modulus: 15.0e6, poisson_ratio: 0.3, friction_angle: 30, cohesion: 0, dilatancy_angle: 0}
    viscosity: {alpha: 0.1, beta: 0}
    initial_stress: {model: k0, water_table: 0.9}
    blocks:
      - {min: [0, 0.3], max: [0.1, 0.5]}
couplings:
  - model: seepage
    between: [soil, water]
    law: {model: darcy, hydraulic_conductivity: 0.001}
walls:
  # Refined along their faces where the water slides along them (docs/VALIDATION.md, Darcy plug).
  - {name: left, holds: [water, soil], slip: free_slip, refinement: 2, block: {min: [-0.04, 0.0], max: [0.0, 1.3], normal: [1, 0]}}
  - {name: partition_under, holds: [water, soil], slip: no_slip, refinement: 2, block: {min: [0.1, 0.1], max: [0.2, 0.14], normal: [0, -1]}}
  - {name: partition_left, holds: [water, soil], slip: free_slip, refinement: 2, block: {min: [0.1, 0.14], max: [0.14, 1.3], normal: [-1, 0]}}
  - {name: partition_right, holds: [water], refinement: 2, block: {min: [0.14, 0.14], max: [0.2, 1.3], normal: [1, 0]}}
  - {name: right, holds: [water], refinement: 2, block: {min: [0.3, 0.0], max: [0.34, 1.3], normal: [-1, 0]}}
  - {name: base, holds: [water], refinement: 2, block: {min: [-0.04, -0.04], max: [0.34, 0.0], normal: [0, 1]}}
  - {name: screen, holds: [soil], slip: no_slip, block: {min: [0.0, 0.26], max: [0.1, 0.3], normal: [0, 1]}}
boundaries:
  - {name: downstream, model: reservoir, layer: water, zone: {min: [0, 0.55], max: [0.1, 1.3]}, level: 0.9}
  - {name: upstream, model: reservoir, layer: water, zone: {min: [0.2, 0.1], max: [0.3, 1.3]}, level: [[0, 1.0], [4, 1.18]]}
probes:
  - {name: flux, model: darcy_flux, layer: water, relative_to: soil, min: [0.0, 0.31], max: [0.1, 0.49]}
  - {name: p_below, model: pressure, layer: water, at: [0.05, 0.2]}
  - {name: p_above, model: pressure, layer: water, at: [0.05, 0.6]}
  - {name: level_left, model: surface_height, layer: water, at: [0.05], band: 0.05}
  - {name: level_right, model: surface_height, layer: water, at: [0.25], band: 0.05}
  - {name: bed_top, model: surface_height, layer: soil, at: [0.05], band: 0.05}
