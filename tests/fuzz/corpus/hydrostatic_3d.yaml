# Still water in a 3D tank: p(z) = rho0 g (H - z). The 3D counterpart of cases/hydrostatic.
name: hydrostatic_3d
dimension: 3
description: water 0.4 m deep at rest in a 0.3 m x 0.3 m tank
particles:
  dx: 0.025
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [0, 0, -9.81]
time:
  end: 4.0
  cfl: 0.2
domain:
  min: [-0.2, -0.2, -0.2]
  max: [0.5, 0.5, 0.8]
output:
  frame_interval: 0.5
  probe_interval: 0.05
phases:
  - name: water
    model: water
    density: 1000
    eos: {model: tait, sound_speed: 22.0}   # > 10 sqrt(g H)
    viscosity: {alpha: 0.02}
    density_diffusion: 0.1
    initial_pressure: hydrostatic
    blocks:
      - {min: [0, 0, 0], max: [0.3, 0.3, 0.4]}
walls:
  - name: tank
    model: dummy
    layers: 3
    box: {min: [0, 0, 0], max: [0.3, 0.3, 0.6], open: [top]}
probes:
  # escaped: particles whose centre has passed the first row of wall particles
  - {name: pressure_l2_error, model: hydrostatic_error, layer: water, surface: 0.4}
  - {name: density_variation, model: density_variation, layer: water}
  - {name: volume, model: volume, layer: water}
  - {name: escaped, model: outside_count, layer: water, min: [0, 0, 0], max: [0.3, 0.3, 0.6], margin_spacings: 0.5}
results:
  - {name: max_l2_error_after_1s, model: maximum, probe: pressure_l2_error, from: 1.0}
  - {name: volume_error, model: relative_change, probe: volume}
