# Heave behind a sheet pile (REFERENCES.md section 4, the flume of Korzani et al. 2018; issue 12):
# a flume 0.50 m wide, a pile at x = 0 down to 0.03 m above the base; the soil stands at 0.22 m
# upstream (x > 0) and 0.07 m downstream, so the embedment is D = 0.04 m. Both sides start under
# water at 0.24 m; the upstream level then rises by 0.24 m over 2.4 s (0.1 m/s, slow against the
# soil's consolidation time, about 0.03 s), the downstream one is held. The flow-net reference
# (h_a = 0.240 dH on Terzaghi's prism) puts the onset of heave at dH = 0.179 m for a thin sheet,
# 0.204 m for this pile (two rows of particles, 10 mm thick). The upstream reservoir fills across
# the whole pool: filled from one end, the water ran over the soil at 0.1-0.3 m/s and tore its
# surface up. `geosph seepage-failure` (docs/USER_GUIDE.md, "Seepage failure") reads the section
# at the end.
name: sheet_pile_heave
dimension: 2
description: sheet pile in a sand flume, the upstream level raised until the downstream soil heaves
particles:
  dx: 0.005
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [0, -9.81]
time:
  end: 2.4
  cfl: 0.2
domain:
  min: [-0.3, -0.05]
  max: [0.3, 0.65]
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
      - {min: [-0.25, 0], max: [-0.005, 0.24], head: 0.24}
      - {min: [0.005, 0], max: [0.25, 0.24], head: 0.24}
      - {min: [-0.005, 0], max: [0.005, 0.03], head: 0.24}    # under the pile
  - name: soil
    model: soil
    grain_density: 2650
    porosity: 0.35
    law: {model: drucker_prager, young_modulus: 15.0e6, poisson_ratio: 0.3, friction_angle: 25, cohesion: 0, dilatancy_angle: 0}
    viscosity: {alpha: 0.1, beta: 0}
    initial_stress: {model: k0, water_table: 0.24}
    blocks:
      - {min: [-0.25, 0], max: [-0.005, 0.07]}
      - {min: [0.005, 0], max: [0.25, 0.22]}
      - {min: [-0.005, 0], max: [0.005, 0.03]}                # under the pile
couplings:
  - model: seepage
    between: [soil, water]
    law: {model: kozeny_carman, grain_diameter: 0.00079}
walls:
  - {name: left, holds: [water, soil], slip: free_slip, layers: 3, block: {min: [-0.265, 0.0], max: [-0.25, 0.6], normal: [1, 0]}}
  - {name: right, holds: [water, soil], slip: free_slip, layers: 3, block: {min: [0.25, 0.0], max: [0.265, 0.6], normal: [-1, 0]}}
  - {name: base, holds: [water, soil], slip: no_slip, layers: 3, block: {min: [-0.265, -0.015], max: [0.265, 0.0], normal: [0, 1]}}
  # The pile in two: below the upstream surface it holds both layers (the seepage coupling counts
  # such a wall as soil of the porosity around it); above, water only: free water beside a soil
  # wall whose kernel just touched a soil particle took the soil's porosity whole (the run blew up
  # there at t = 1.27 s).
  - {name: pile, holds: [water, soil], slip: free_slip, layers: 2, segment: {from: [0.0, 0.03], to: [0.0, 0.225]}}
  - {name: pile_top, holds: [water], layers: 2, segment: {from: [0.0, 0.225], to: [0.0, 0.6]}}
boundaries:
  - {name: downstream, model: reservoir, layer: water, zone: {min: [-0.25, 0.12], max: [-0.15, 0.6]}, level: 0.24}
  - {name: upstream, model: reservoir, layer: water, zone: {min: [0.005, 0.225], max: [0.25, 0.6]}, level: [[0, 0.24], [2.4, 0.48]]}
probes:
  - {name: level_upstream, model: surface_height, layer: water, at: [0.2], band: 0.05}
  - {name: level_downstream, model: surface_height, layer: water, at: [-0.2], band: 0.05}
  - {name: surface_at_pile, model: surface_height, layer: soil, at: [-0.015], band: 0.01}
  - {name: surface_far, model: surface_height, layer: soil, at: [-0.2], band: 0.05}
  - {name: p_prism_base, model: pressure, layer: water, at: [-0.01, 0.03]}
  - {name: p_tip, model: pressure, layer: water, at: [0.0, 0.025]}
seepage_failure:
  pile: pile
  upstream: upstream
  downstream: downstream
  flume: {left: -0.25, right: 0.25, base: 0, upstream_surface: 0.22, downstream_surface: 0.07}
