# Infinite slope, dry, by strength reduction (REFERENCES 5, Lu & Godt 2008 form with no suction):
# FS = tan(phi') / tan(b) + 2 c' / (gamma z sin 2b) = 0.834 for b = 40 deg, phi' = 35 deg, c' = 0,
# gamma = 18 kN/m^3, z = 1 m (the vertical depth: the layer is z cos b = 0.766 m deep normal to the slope). The slope is a strip periodic along x, in its own frame: the layer
# lies flat on a rough base and gravity is tilted by b, g = 9.81 (sin b, -cos b). It starts from
# the infinite layer's geostatic state (sigma_xz = rho g_x (z - y)) under damping; a factor fails
# when the surface keeps moving. The suction case beside it (infinite_slope_suction.yaml) adds a
# uniform suction stress.
name: infinite_slope
dimension: 2
description: infinite slope, dry, b = 40 deg, phi' = 35 deg, periodic strip, strength reduction
particles:
  dx: 0.076604  # ten rows over the layer's depth normal to the slope, z cos b = 0.76604 m
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [6.305746, -7.514896]  # 9.81 m/s^2 tilted by b = 40 deg
time:
  end: 4.0
  cfl: 0.2
domain:
  min: [0, -0.4]
  max: [0.76604, 1.2]  # the period along x: ten spacings
  periodic: [x]
output:
  frame_interval: 0.5
  probe_interval: 0.02
phases:
  - name: soil
    model: soil
    density: 1834.86  # gamma / g = 18 kN/m^3 / 9.81 m/s^2
    law: {model: drucker_prager, young_modulus: 2.0e7, poisson_ratio: 0.3, cohesion: 0, friction_angle: 35,
          dilatancy_angle: 35}
    viscosity: {alpha: 0.1, beta: 0}
    damping: {coefficient: 0.02, until: 1.0e6}  # quasi-static: damped all through
    initial_stress: {model: k0, k0: 2.0}  # inside the yield cone at this tilt (K0 = nu / (1 - nu) is not)
    blocks:
      - {min: [0, 0], max: [0.76604, 0.76604]}
walls:
  # 3 rows: the kernel support 2h = 2.6 dx.
  - {name: base, holds: [soil], slip: no_slip, block: {min: [0, -0.229812], max: [0.76604, 0], normal: [0, 1]}}
probes:
  - {name: surface_displacement, model: displacement, layer: soil, at: [0.344718, 0.727738]}
  - {name: max_displacement, model: displacement, layer: soil}
strength_reduction:
  factors: {from: 0.70, to: 1.0, step: 0.02}
  probe: surface_displacement
  # m over the last quarter of the run: damped all through, a strip past its limit creeps at a
  # steady rate (1.5 mm/s at 0.84 dry) that a 10 mm limit took for standing (0.88 dry)
  growth_limit: 0.001
