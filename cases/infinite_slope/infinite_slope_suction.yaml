# Infinite slope under suction, by strength reduction (REFERENCES 5, Lu & Godt 2008):
# FS = tan(phi') / tan(b) + 2 c' / (gamma z sin 2b) - sigma_s (tan b + cot b) tan(phi') / (gamma z)
# with the suction stress sigma_s = -S_e s: b = 40 deg, phi' = 35 deg, c' = 0, gamma = 18 kN/m^3,
# z = 1 m (the vertical depth: the layer is z cos b = 0.766 m deep normal to the slope) give FS = 1.084 at sigma_s = -3.16 kPa (1.0 at 2.1, 1.344 at 6.45, 1.606 at 9.77 kPa). The slope is a strip periodic along x, in its own frame: the layer
# lies flat on a rough base and gravity is tilted by b, g = 9.81 (sin b, -cos b). It starts from
# the infinite layer's geostatic state (sigma_xz = rho g_x (z - y)) under damping; a factor fails
# when the surface keeps moving. The suction is held uniform over the layer by the richards
# coupling (a held zone); the soil is saturated at it (Brooks-Corey with an air entry of 2 m of
# head), so S_e = 1 and sigma_s = -s = gamma_w psi: psi = -0.32212 m for 3.16 kPa (-0.21407,
# -0.65749, -0.99592 m for 2.1, 6.45, 9.77 kPa). gamma = 18 kN/m^3 with the pore water: porosity
# 0.4, dry density 1434.86 kg/m^3.
name: infinite_slope_suction
dimension: 2
description: infinite slope under a suction stress of 3.16 kPa, b = 40 deg, phi' = 35 deg, periodic strip, strength reduction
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
    porosity: 0.4
    grain_density: 2391.44  # dry 1434.86 kg/m^3; with the water gamma = 18 kN/m^3
    law: {model: drucker_prager, young_modulus: 2.0e7, poisson_ratio: 0.3, cohesion: 0, friction_angle: 35,
          dilatancy_angle: 35}
    viscosity: {alpha: 0.1, beta: 0}
    damping: {coefficient: 0.02, until: 1.0e6}  # quasi-static: damped all through
    initial_stress: {model: k0, k0: 2.0}  # inside the yield cone at this tilt (K0 = nu / (1 - nu) is not)
    blocks:
      - {min: [0, 0], max: [0.76604, 0.76604]}
couplings:
  - model: richards
    between: [soil]
    retention: {model: brooks_corey, air_entry_head: 2.0, lambda: 1, residual_saturation: 0}
    hydraulic_conductivity: 1.0e-5
    specific_storage: 1.0e-4
    initial_pressure_head: -0.32212
    held: [{min: [-1, -1], max: [2, 2], pressure_head: -0.32212}]
walls:
  # 3 rows: the kernel support 2h = 2.6 dx.
  - {name: base, holds: [soil], slip: no_slip, block: {min: [0, -0.229812], max: [0.76604, 0], normal: [0, 1]}}
probes:
  - {name: surface_displacement, model: displacement, layer: soil, at: [0.344718, 0.727738]}
  - {name: max_displacement, model: displacement, layer: soil}
strength_reduction:
  factors: {from: 0.90, to: 2.0, step: 0.02}
  probe: surface_displacement
  # m over the last quarter of the run: damped all through, a strip past its limit creeps at a
  # steady rate (1.5 mm/s at 0.84 dry) that a 10 mm limit took for standing (0.88 dry)
  growth_limit: 0.001
