# Seepage through an embankment from near its steady state (cases/embankment_seepage, issue 12):
# the same section, with the pore water placed at the start below the app's own flow-net line
# (its 5 mm grid, rounded to 0.1 mm), at the hydrostatic pressure under it. The line at the end
# shows whether the flow net's line is the run's steady one at a resolution where a run from dry
# would not reach it: the slow mode of the filling takes some 10^4 s (docs/VALIDATION.md,
# "Embankment seepage"). At lambda = 1000 (the line of a steady Darcy flow does not depend on k;
# the pore velocities, up to 0.1 m/s, stay small against the drag's).
name: embankment_seepage_steady_start
dimension: 2
description: seepage through an embankment from the flow net's phreatic line
particles:
  dx: 0.01
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [0, -9.81]
time:
  end: 5.0
  cfl: 0.2
domain:
  min: [-0.45, -0.1]
  max: [1.85, 0.7]
output:
  frame_interval: 1.0
  probe_interval: 0.1
phases:
  - name: water
    model: water
    density: 1000
    eos: {model: tait, sound_speed: 40}
    viscosity: {alpha: 0.02}
    # Water entering dry soil must take the pores' porosity into its partial density as it goes:
    # with the volume continuity its intrinsic density rose by 1 / n at the upstream face and the
    # run blew up within 0.6 s.
    pore_continuity: mixture_flux
    blocks:
      # The reservoir, and the pores below the flow net's line.
      - {min: [-0.3, 0], max: [1.2, 0.3],
         surface: [[-0.3, 0.3], [0.3, 0.3], [0.35, 0.2852], [0.40, 0.2742], [0.45, 0.2642],
                   [0.50, 0.2544], [0.55, 0.2446], [0.60, 0.2345], [0.65, 0.2241], [0.70, 0.2133],
                   [0.75, 0.2020], [0.80, 0.1899], [0.85, 0.1771], [0.90, 0.1631], [0.95, 0.1480],
                   [1.00, 0.1312], [1.05, 0.1118], [1.10, 0.0880], [1.1225, 0.0775], [1.2, 0]]}
  - name: soil
    model: soil
    grain_density: 2600  # gamma_s = 25.5 kN/m^3
    porosity: 0.4
    law: {model: linear_elastic, young_modulus: 3.0e6, poisson_ratio: 0.3}
    viscosity: {alpha: 0.1, beta: 0}
    artificial_stress: {epsilon: 0}
    initial_stress: {model: k0, water_table: 0.2}  # the wet part's buoyancy, roughly
    blocks:
      - {min: [0, 0], max: [1.2, 0.4], surface: [[0, 0], [0.4, 0.4], [0.8, 0.4], [1.2, 0]]}
couplings:
  - model: seepage
    between: [soil, water]
    law: {model: darcy, hydraulic_conductivity: 0.11}  # lambda 1.1e-4 m/s, lambda = 1000
walls:
  - {name: base, holds: [water, soil], slip: no_slip, block: {min: [-0.36, -0.06], max: [1.76, 0.0], normal: [0, 1]}}
  - {name: upstream_end, holds: [water], block: {min: [-0.36, 0.0], max: [-0.3, 0.6], normal: [1, 0]}}
  - {name: downstream_end, holds: [water], block: {min: [1.7, 0.0], max: [1.76, 0.6], normal: [-1, 0]}}
boundaries:
  - {name: reservoir, model: reservoir, layer: water, zone: {min: [-0.3, 0.1], max: [-0.1, 0.6]}, level: 0.3, tolerance: 0.0025}
  # The water that leaves the seepage face runs down the slope and off the floor here.
  - {name: drain, model: outflow, layer: water, zone: {min: [1.4, 0.0], max: [1.7, 0.6]}}
probes:
  - {name: level, model: surface_height, layer: water, at: [-0.2], band: 0.1}
  - {name: crest_settlement, model: displacement, layer: soil, at: [0.6, 0.4]}
seepage_failure:
  # The app reads the phreatic line at these stations (the pore water's free surface, averaged
  # over 0.02 m) and sets it beside its own flow net of the section with a free surface.
  upstream: reservoir
  embankment: {stations: [0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1], band: 0.02}
  time_scale: 1000     # the case's k is 1000 times the soil's: 5 s of run stand for 5,000 s
  final_window: 1.0    # s: the line at the end, the mean over the run's last 1 s
