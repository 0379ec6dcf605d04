# Still water in a tank: p(z) = rho0 g (H - z). REFERENCES.md section 2, hydrostatic tank.
name: hydrostatic
dimension: 2
description: water column 1 m deep at rest in a 1 m wide tank; pressure profile and drift over 10 s
particles:
  dx: 0.02
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [0, -9.81]
time:
  end: 10.0
  cfl: 0.2
domain:
  min: [-0.2, -0.2]
  max: [1.2, 1.6]
output:
  frame_interval: 0.5
  probe_interval: 0.05
phases:
  - name: water
    model: water
    density: 1000
    eos: {model: tait, sound_speed: 35.0}   # > 10 sqrt(g H): density varies < 1 %
    viscosity: {alpha: 0.02}
    xsph: 0.001
    density_diffusion: 0.1
    initial_pressure: hydrostatic
    blocks:
      - {min: [0, 0], max: [1, 1]}
walls:
  - name: tank
    model: dummy
    layers: 3
    box: {min: [0, 0], max: [1, 1.4], open: [top]}
probes:
  # escaped: particles whose centre has passed the first row of wall particles
  - {name: pressure_l2_error, model: hydrostatic_error, layer: water, surface: 1.0}
  - {name: p_bottom, model: pressure, layer: water, at: [0.5, 0.05]}
  - {name: density_variation, model: density_variation, layer: water}
  - {name: volume, model: volume, layer: water}
  - {name: level, model: surface_height, layer: water, at: [0.5]}
  - {name: escaped, model: outside_count, layer: water, min: [0, 0], max: [1, 1.4], margin_spacings: 0.5}
results:
  - {name: p_bottom_drift_after_2s, model: range, probe: p_bottom, from: 2.0}
  - {name: volume_error, model: relative_change, probe: volume}
  - {name: max_l2_error_after_2s, model: maximum, probe: pressure_l2_error, from: 2.0}
