# Martin & Moyce (1952) dam break: a water column of width a = 0.5 m and height 2a collapses
# onto a dry bed. REFERENCES.md section 2. Scored: RMS of dZ/Z against the table for T < 3,
# T = t sqrt(2 g / a), Z = front / a, front measured from the back wall.
name: dam_break
dimension: 2
description: Martin & Moyce dam break, a = 0.5 m, H = 2a = 1 m
particles:
  dx: 0.02          # H/dx = 50; run with --set particles.dx=0.0416666666667 / 0.01 for H/dx = 24 / 100
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [0, -9.81]
time:
  end: 1.0
  cfl: 0.2
domain:
  min: [-0.2, -0.2]
  max: [5.2, 2.0]
output:
  frame_interval: 0.05
  probe_interval: 0.005
phases:
  - name: water
    model: water
    density: 1000
    eos: {model: tait, sound_speed: 40}   # about 10 x the Ritter front speed 2 sqrt(g a)
    viscosity: {alpha: 0.02}
    xsph: 0.001
    density_diffusion: 0.1
    initial_pressure: hydrostatic
    blocks:
      - {min: [0, 0], max: [0.5, 1.0]}
walls:
  - name: tank
    model: dummy
    layers: 3
    box: {min: [0, 0], max: [5.0, 1.5], open: [top]}
probes:
  # escaped: particles whose centre has passed the first row of wall particles
  - {name: front, model: furthest_particle, layer: water, axis: x, origin: 0.0}
  - {name: volume, model: volume, layer: water}
  - {name: escaped, model: outside_count, layer: water, min: [0, 0], max: [5.0, 1.5], margin_spacings: 0.5}
results:
  # time_scale = sqrt(2 g / a) = 6.2642, value_scale = 1 / a = 2.
  - name: front_rms_T_below_3
    model: reference_rms
    probe: front
    time_scale: 6.2642
    value_scale: 2.0
    until: 3.0
    reference: [[0.832, 1.217], [1.219, 1.474], [1.997, 2.292], [2.547, 2.995], [3.345, 4.134],
                [4.034, 4.944], [4.418, 5.881], [5.091, 6.980], [5.685, 7.945]]
  - name: front_rms_all
    model: reference_rms
    probe: front
    time_scale: 6.2642
    value_scale: 2.0
    reference: [[0.832, 1.217], [1.219, 1.474], [1.997, 2.292], [2.547, 2.995], [3.345, 4.134],
                [4.034, 4.944], [4.418, 5.881], [5.091, 6.980], [5.685, 7.945]]
  - {name: volume_error, model: relative_change, probe: volume}
