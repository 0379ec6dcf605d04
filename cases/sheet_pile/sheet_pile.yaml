# The seed paper's test (Satomi, Bui, Sako, Fukagawa): water stands higher on one side of a sheet
# pile and flows under it until the levels on both sides agree. REFERENCES.md section 1.
# This is the two-layer wall the paper proposes; sheet_pile_one_layer.yaml is the comparison.
# Mass conservation puts the final level at (A1 h1 + A2 h2) / (A1 + A2) = 0.600 m here
# (A1 = A2 = 0.98 m, h1 = 0.8 m, h2 = 0.4 m; the gap under the pile is full throughout).
name: sheet_pile
dimension: 2
description: sheet pile with a two-layer dummy-particle wall, gap 0.2 m under it
particles:
  dx: 0.02
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [0, -9.81]
time:
  end: 20.0
  cfl: 0.2
domain:
  min: [-0.2, -0.2]
  max: [2.2, 1.6]
output:
  frame_interval: 0.25
  probe_interval: 0.02
phases:
  - name: water
    model: water
    density: 1000
    eos: {model: tait, sound_speed: 28.0}   # 10 sqrt(g h1)
    viscosity: {alpha: 0.05}
    xsph: 0.001
    density_diffusion: 0.1
    initial_pressure: hydrostatic
    blocks:
      - {min: [0, 0], max: [1.0, 0.8]}
      - {min: [1.0, 0], max: [2.0, 0.4]}
walls:
  - name: tank
    model: dummy
    layers: 3
    box: {min: [0, 0], max: [2.0, 1.2], open: [top]}
  - name: pile
    model: dummy
    layers: 2
    segment: {from: [1.0, 0.2], to: [1.0, 1.2]}
probes:
  # escaped: particles whose centre has passed the first row of wall particles
  - {name: level_left, model: surface_height, layer: water, at: [0.49]}
  - {name: level_right, model: surface_height, layer: water, at: [1.51]}
  - {name: volume, model: volume, layer: water}
  - {name: escaped, model: outside_count, layer: water, min: [0, 0], max: [2.0, 1.2], margin_spacings: 0.5}
results:
  - {name: level_difference, model: difference, of: [level_left, level_right]}
  - {name: volume_error, model: relative_change, probe: volume}
