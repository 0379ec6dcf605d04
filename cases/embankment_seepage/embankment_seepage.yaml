# Seepage through an embankment (REFERENCES.md section 4, Bui & Nguyen 2017; issue 12): a dry,
# elastic embankment 0.4 m high with a 0.4 m crest and 1:1 slopes on an impermeable base; the
# reservoir on its upstream side is held at 0.3 m, and the water seeps through until the
# phreatic line is steady, leaves by the seepage face on the downstream slope and drains off the
# floor beyond the toe. Scored on the phreatic line (the pore water's free surface at stations
# across the section) against the steady flow net of the same section with a free surface, and on
# the time to steady state against the paper's 1,151 s.
# Time scaling: Darcy flow with a rigid skeleton and incompressible water is quasi-static, so its
# times go as 1 / k: the case runs at k = lambda 1.1e-4 m/s with lambda = 100 and its times are
# physical times / lambda (docs/VALIDATION.md, "Embankment seepage", shows runs at other lambda
# agreeing over the time each covers). The line needs some 7,000 s to settle (the filling's slow
# mode): 100 s of run at dx = 0.02, about 40 minutes on one core; the paper's dx = 0.01 costs
# eight times as much (VALIDATION runs it at lambda = 1000). Known defect: near 11,700 s a water
# particle that had crept into the upstream wall at the reservoir's surface stopped a longer run.
name: embankment_seepage
dimension: 2
description: seepage through a dry embankment from a held reservoir to a seepage face
particles:
  dx: 0.02
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [0, -9.81]
time:
  end: 100.0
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
    # The reservoir against the upstream slope (upstream toe at x = 0), at rest.
    blocks:
      - {min: [-0.3, 0], max: [0.3, 0.3], bottom: [[-0.3, 0], [0, 0], [0.3, 0.3]]}
  - name: soil
    model: soil
    grain_density: 2600  # gamma_s = 25.5 kN/m^3
    porosity: 0.4
    law: {model: linear_elastic, young_modulus: 3.0e6, poisson_ratio: 0.3}
    viscosity: {alpha: 0.1, beta: 0}
    artificial_stress: {epsilon: 0}
    initial_stress: {model: k0}
    blocks:
      - {min: [0, 0], max: [1.2, 0.4], surface: [[0, 0], [0.4, 0.4], [0.8, 0.4], [1.2, 0]]}
couplings:
  - model: seepage
    between: [soil, water]
    law: {model: darcy, hydraulic_conductivity: 1.1e-2}  # lambda 1.1e-4 m/s, lambda = 100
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
  time_scale: 100      # the case's k is 100 times the soil's
  final_window: 10.0   # s: the line at the end, the mean over the run's last 10 s
