# Still water in a narrow leg (the legs of cases/darcy_plug): 0.1 m wide, five particles across
# at dx = 0.02, every one within the kernel's reach of a side wall. The water's rows may sit
# anywhere against the side walls' rows: here a quarter spacing above them (the block and the
# base raised by `offset`), where a wall at the fluid's own spacing puts the lattice error of its
# kernel sums, times 2 p, into the pressure (6 % at the bottom). The side walls are refined
# along their faces (rows dx / 2 apart there), which leaves a thirtieth of it. Scored on the
# pressure 0.1 m above the base against rho g times its depth below the free surface.
name: narrow_leg
dimension: 2
description: still water in a leg five particles wide, its rows a quarter spacing off the walls'
particles:
  dx: 0.02
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [0, -9.81]
time:
  end: 0.8
  cfl: 0.2
domain:
  min: [-0.1, -0.1]
  max: [0.3, 1.0]
output:
  frame_interval: 0.4
  probe_interval: 0.01
phases:
  - name: water
    model: water
    density: 1000
    eos: {model: tait, sound_speed: 40}
    viscosity: {alpha: 0.02}
    initial_pressure: hydrostatic
    blocks:
      - {min: [0, 0.005], max: [0.1, 0.705]}
walls:
  - {name: left, holds: [water], refinement: 2, block: {min: [-0.04, 0.0], max: [0.0, 0.8], normal: [1, 0]}}
  - {name: right, holds: [water], refinement: 2, block: {min: [0.1, 0.0], max: [0.14, 0.8], normal: [-1, 0]}}
  - {name: base, holds: [water], refinement: 2, block: {min: [-0.04, -0.035], max: [0.14, 0.005], normal: [0, 1]}}
probes:
  - {name: p_bottom, model: pressure, layer: water, at: [0.05, 0.105]}
  - {name: level, model: surface_height, layer: water, at: [0.05], band: 0.1}
