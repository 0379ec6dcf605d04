# Ergun permeameter (REFERENCES.md section 4, issue 12): head loss against flux from Darcy's
# regime into the inertial one. A saturated plug 0.4 m long (porosity 0.4, grains d) rests on a
# screen in the left leg of a U-tube; the left level is held at 1.1 m, the right one lower, so
# water flows down through the plug. Ergun's law gives the drag: k = rho_w g n^3 d^2 /
# (150 mu (1 - n)^2) and the inertial b = 1.75 (1 - n) / (g n^3 d), so that the head falls at
# i = q / k + b q^2. The particle Reynolds number rho_w q d / mu runs from about 0.1 (d = 0.2 mm)
# to 100 (d = 3 mm) at i = 1 (docs/VALIDATION.md, "Ergun permeameter"). Scored on the head lost
# across the plug's middle half (box-averaged piezometers 0.1 m inside each face, clear of the
# faces' kernel-smeared bands) against the volume-weighted flux through it.
# Shipped: d = 1 mm at i about 1 (q near 0.0098 m/s, Re near 10, b q^2 a sixth of i).
name: ergun_permeameter
dimension: 2
description: Ergun permeameter, steady downward flow through a plug between held heads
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
  max: [0.4, 1.5]
output:
  frame_interval: 0.1
  probe_interval: 0.01
phases:
  - name: water
    model: water
    density: 1000
    eos: {model: tait, sound_speed: 40}
    viscosity: {alpha: 0.02}
    # The water starts from the steady head field (1.1 m above the plug, the right leg's level
    # below it, falling linearly through the plug) at rest.
    blocks:
      - {min: [0, 0], max: [0.3, 0.1], head: 0.7}             # under the partition
      - {min: [0, 0.1], max: [0.1, 0.3], head: 0.7}           # below the plug
      - {min: [0.2, 0.1], max: [0.3, 0.7]}                    # the right leg, up to its level
      - {min: [0, 0.3], max: [0.1, 0.7], head: [[0.3, 0.7], [0.7, 1.1]]}  # the plug's pores
      - {min: [0, 0.7], max: [0.1, 1.1]}                      # above the plug
  - name: soil
    model: soil
    grain_density: 2650
    porosity: 0.4
    law: {model: linear_elastic, young_modulus: 10.0e6, poisson_ratio: 0.3}
    viscosity: {alpha: 0.1, beta: 0}
    # Elastic and in compression: Gray's term only ran away beside the no-slip partition
    # (cases/darcy_plug).
    artificial_stress: {epsilon: 0}
    initial_stress: {model: k0, water_table: 1.1}
    blocks:
      - {min: [0, 0.3], max: [0.1, 0.7]}
couplings:
  - model: seepage
    between: [soil, water]
    law: {model: ergun, grain_diameter: 0.001, viscosity: 1.0e-3}
walls:
  - {name: left, holds: [water, soil], slip: free_slip, refinement: 2, block: {min: [-0.04, 0.0], max: [0.0, 1.4], normal: [1, 0]}}
  - {name: partition_under, holds: [water, soil], slip: no_slip, refinement: 2, block: {min: [0.1, 0.1], max: [0.2, 0.14], normal: [0, -1]}}
  - {name: partition_left, holds: [water, soil], slip: no_slip, refinement: 2, block: {min: [0.1, 0.14], max: [0.14, 1.4], normal: [-1, 0]}}
  - {name: partition_right, holds: [water], refinement: 2, block: {min: [0.14, 0.14], max: [0.2, 1.4], normal: [1, 0]}}
  - {name: right, holds: [water], refinement: 2, block: {min: [0.3, 0.0], max: [0.34, 1.4], normal: [-1, 0]}}
  - {name: base, holds: [water], refinement: 2, block: {min: [-0.04, -0.04], max: [0.34, 0.0], normal: [0, 1]}}
  - {name: screen, holds: [soil], slip: no_slip, block: {min: [0.0, 0.26], max: [0.1, 0.3], normal: [0, 1]}}
boundaries:
  # Each level may stray a quarter spacing before water is added or taken off: held to half a
  # particle's volume, the level probe's own noise (0.6 mm here) kept both reservoirs adding and
  # removing particles every few steps, 10-40 times the net flow.
  - {name: upstream, model: reservoir, layer: water, zone: {min: [0, 0.75], max: [0.1, 1.4]}, level: 1.1, tolerance: 0.0025}
  - {name: downstream, model: reservoir, layer: water, zone: {min: [0.2, 0.1], max: [0.3, 1.4]}, level: 0.7, tolerance: 0.0025}
probes:
  # The flux and two piezometers over the plug's middle half; two more 0.1 m beyond its faces.
  - {name: flux, model: darcy_flux, layer: water, relative_to: soil, min: [0.0, 0.4], max: [0.1, 0.6]}
  - {name: head_upper, model: head, layer: water, min: [0.0, 0.58], max: [0.1, 0.62]}
  - {name: head_lower, model: head, layer: water, min: [0.0, 0.38], max: [0.1, 0.42]}
  - {name: head_above, model: head, layer: water, min: [0.0, 0.78], max: [0.1, 0.82]}
  - {name: head_below, model: head, layer: water, min: [0.0, 0.18], max: [0.1, 0.22]}
  - {name: level_left, model: surface_height, layer: water, at: [0.05], band: 0.05}
  - {name: level_right, model: surface_height, layer: water, at: [0.25], band: 0.05}
  - {name: plug_top, model: surface_height, layer: soil, at: [0.05], band: 0.05}
results:
  # Means from 0.3 s, once the flow has settled (downward flux positive).
  - {name: flux, model: mean, probe: flux, from: 0.3, scale: -1}
  - {name: gradient, model: mean, of: [head_upper, head_lower], from: 0.3, scale: 5}  # over 0.2 m
  - {name: gradient_across, model: mean, of: [head_above, head_below], from: 0.3, scale: 1.6666666667}  # over 0.6 m
