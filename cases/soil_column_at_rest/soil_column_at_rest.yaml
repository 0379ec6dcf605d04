# Dry soil column at rest (REFERENCES.md section 3): H = 1 m, rho = 2100 kg/m^3, E = 15 MPa,
# nu = 0.366 (elastic K0 = nu / (1 - nu) = 0.577 = 1 - sin 25 deg), Drucker-Prager c = 0,
# phi = 25 deg. Started from the K0 state; scored on the normalised L2 error of sigma_v and
# sigma_h. The periodic sides of the reference are free-slip walls here (no lateral strain,
# no shear on the sides: the same state).
name: soil_column_at_rest
dimension: 2
description: dry soil column at rest, K0 state, free-slip sides, fixed base
particles:
  dx: 0.025
kernel:
  model: cubic_spline
  h_over_dx: 1.3
gravity: [0, -9.81]
time:
  end: 0.5
  cfl: 0.2
domain:
  min: [-0.2, -0.2]
  max: [0.4, 1.4]
output:
  frame_interval: 0.05
  probe_interval: 0.005
phases:
  - name: soil
    model: soil
    density: 2100
    law: {model: drucker_prager, young_modulus: 15.0e6, poisson_ratio: 0.366, cohesion: 0, friction_angle: 25}
    viscosity: {alpha: 0.1, beta: 0}
    artificial_stress: {epsilon: 0.5, exponent: 2.55}
    initial_stress: {model: k0}
    blocks:
      - {min: [0, 0], max: [0.2, 1.0]}
walls:
  # Walls 0.1 m thick (at least 2h at every dx used): a fixed base under the sides too, free-slip sides.
  - {name: base, holds: [soil], slip: no_slip, block: {min: [-0.1, -0.1], max: [0.3, 0.0], normal: [0, 1]}}
  - {name: left, holds: [soil], slip: free_slip, block: {min: [-0.1, 0.0], max: [0.0, 1.2], normal: [1, 0]}}
  - {name: right, holds: [soil], slip: free_slip, block: {min: [0.2, 0.0], max: [0.3, 1.2], normal: [-1, 0]}}
probes:
  - {name: sigma_v_error, model: geostatic_error, layer: soil, surface: 1.0, density: 2100, k0: 0.5773, component: vertical}
  - {name: sigma_h_error, model: geostatic_error, layer: soil, surface: 1.0, density: 2100, k0: 0.5773, component: horizontal}
  - {name: top, model: surface_height, layer: soil, at: [0.1], band: 0.05}
results:
  - {name: max_sigma_v_error, model: maximum, probe: sigma_v_error}
  - {name: max_sigma_h_error, model: maximum, probe: sigma_h_error}
