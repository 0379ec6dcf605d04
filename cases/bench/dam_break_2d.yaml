# The performance reference case (docs/PERFORMANCE.md): DualSPHysics' 2D dam break set-up.
# Water column 1 m wide x 2 m high at the left of a 4 m x 3 m tank, Wendland kernel with
# h = sqrt(2) dx, Tait with c0 = 20 sqrt(g H) = 88.6 m/s, CFL 0.2, artificial viscosity 0.02,
# density diffusion 0.1, XSPH eps = 0.001. Set dx from the command line:
#   --set particles.dx=0.01 (20,000 water particles), 0.004464 (1/224: 100,352), 0.0014144 (1/707: 999,698)
name: dam_break_2d
dimension: 2
description: benchmark dam break, 1 m x 2 m column in a 4 m x 3 m tank
particles:
  dx: 0.01
kernel:
  model: wendland_c2
  h_over_dx: 1.4142135623731
gravity: [0, -9.81]
time:
  end: 0.5
  cfl: 0.2
output:
  frame_interval: 0.05
  probe_interval: 0.01
phases:
  - name: water
    model: water
    density: 1000
    eos: {model: tait, sound_speed: 88.6}
    viscosity: {alpha: 0.02}
    xsph: 0.001
    density_diffusion: 0.1
    initial_pressure: hydrostatic
    blocks:
      - {min: [0, 0], max: [1, 2]}
walls:
  - name: tank
    model: dummy
    layers: 3
    box: {min: [0, 0], max: [4, 3]}
probes:
  - {name: front, model: furthest_particle, layer: water, axis: x}
