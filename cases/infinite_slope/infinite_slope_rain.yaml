# Rain on an infinite slope held up by suction: the strip of infinite_slope_suction.yaml (b = 40
# deg, phi' = 35 deg, c' = 0, associated Drucker-Prager, periodic along x under tilted gravity),
# in a van Genuchten soil (alpha_vg = 1 1/m, n_vg = 2, porosity 0.4, k_sat = 1e-5 m/s) at rest
# with no flow across the slope (pressure head -0.9 m at the base, hydrostatic normal to it: -1.49
# m at the surface; the suction stress S_e s is 6.6 kPa at the base, FS 1.39 there). Rain of 20
# mm/h per area of the slope's surface wets it from the top, the impermeable base collects the
# water, and the slope slides when the suction stress at its base has fallen to what the dry FS
# of 0.834 needs: Lu and Godt's FS from the suction stress at the base row and the weight above
# it (probes base_mean_pore_pressure and stored_water) crosses 1 when the slope starts to slide.
# Hydraulic time runs 1000 times faster than the mechanics' (k_sat and the rain times 1000, and
# the results' times times 1000): the mechanics stay quasi-static (damping all through) while the
# front takes hours. Results in real time: time_to_failure (s), when the surface gauge has moved
# 5 cm. `geosph rainfall-slope` (or run) adds the gauges against real time, the wetting front and
# the slip surface; with --states dry,saturated,unsaturated the strip dry and saturated by
# strength reduction beside the rain run (docs/USER_GUIDE.md, "Rainfall on a slope").
name: infinite_slope_rain
dimension: 2
description: rain on an infinite slope under suction, periodic strip, time to failure
particles:
  dx: 0.076604  # ten rows over the layer's depth normal to the slope, 0.76604 m
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [6.305746, -7.514896]  # 9.81 m/s^2 tilted by b = 40 deg
time:
  end: 21.6  # 6 h of rain at the time scale of 1000
  cfl: 0.2
domain:
  min: [0, -0.4]
  max: [0.76604, 1.2]  # the period along x: ten spacings
  periodic: [x]
output:
  frame_interval: 1.2
  probe_interval: 0.05
phases:
  - name: soil
    model: soil
    porosity: 0.4
    grain_density: 2391.44  # dry 1434.86 kg/m^3
    law: {model: drucker_prager, young_modulus: 2.0e7, poisson_ratio: 0.3, cohesion: 0, friction_angle: 35,
          dilatancy_angle: 35}
    viscosity: {alpha: 0.1, beta: 0}
    artificial_stress: {epsilon: 0.5, exponent: 2.55}
    damping: {coefficient: 0.02, until: 1.0e6}  # quasi-static: damped all through
    initial_stress: {model: k0, k0: 2.0}  # inside the yield cone at this tilt (K0 = nu / (1 - nu) is not)
    blocks:
      - {min: [0, 0], max: [0.76604, 0.76604]}
couplings:
  - model: richards
    between: [soil]
    retention: {model: van_genuchten, alpha: 1.0, n: 2.0}
    hydraulic_conductivity: 1.0e-2  # 1e-5 m/s times the time scale
    # height: normal to the slope times cos b (the base at 0): no flow across the slope
    initial_pressure_head: [[0, -0.9], [0.6, -1.5]]
    rain: [{min: [-1, 0.7], max: [2, 0.8], intensity: 20000}]  # 20 mm/h times the time scale
walls:
  # 3 rows: the kernel support 2h = 2.6 dx.
  - {name: base, holds: [soil], slip: no_slip, block: {min: [0, -0.229812], max: [0.76604, 0], normal: [0, 1]}}
probes:
  - {name: surface_displacement, model: displacement, layer: soil, at: [0.344718, 0.727738]}
  - {name: base_mean_pore_pressure, model: field_mean, layer: soil, field: mean_pore_pressure, min: [-1, 0], max: [2, 0.076604]}
  - {name: base_pressure_head, model: field_mean, layer: soil, field: pressure_head, min: [-1, 0], max: [2, 0.076604]}
  - {name: surface_pressure_head, model: field_mean, layer: soil, field: pressure_head, min: [-1, 0.689436], max: [2, 0.8]}
  - {name: stored_water, model: field_integral, layer: soil, field: water_content, per_area: 0.76604}
  - {name: wetting_front, model: wetting_front, layer: soil, field: pressure_head, reaches: -0.5}
results:
  - {name: time_to_failure, model: first_time, probe: surface_displacement, reaches: 0.05, scale: 1000}
rainfall_slope:
  # `geosph rainfall-slope`: the slope fails when the surface gauge has moved 5 cm; times in real
  # time (the run's times the time scale).
  gauges: [surface_displacement]
  failure_displacement: 0.05
  time_scale: 1000
  pressure_head_gauges: [surface_pressure_head, base_pressure_head]
  wetting_front: wetting_front
  states:  # --states dry,saturated,unsaturated: the same strip dry and saturated by strength reduction
    duration: 4.0  # s of run per factor
    # The case's associated law (Lu and Godt's limit equilibrium is its limit load; with psi = 0
    # the strip's factor follows its K0 start); 1 mm over the last second, as infinite_slope.yaml.
    growth_limit: 0.001
    dry: {factors: {from: 0.70, to: 1.2, step: 0.02}}
    saturated:
      # slope-parallel seepage with the water table at the surface: psi = z cos^2 b below it, the
      # layer's height normal to the slope times cos b (0.58682 m) less the height
      pressure_head: [[0, 0.58682], [0.58682, 0]]
      factors: {from: 0.30, to: 1.0, step: 0.02}
      # K0 = 4: at K0 = 2 the saturated start has a principal effective stress in tension at the
      # base (the shear is 1.84 times the normal effective stress) and the strip is unstable
      set: ["phases.0.initial_stress.k0=4"]
