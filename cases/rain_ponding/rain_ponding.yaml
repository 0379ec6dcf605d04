# Rain on the Green-Ampt soil of cases/green_ampt until it ponds: 20 mm/h (above K = 6.5 mm/h)
# on the surface row from t = 0, an impermeable top wall above it. All of the rain enters until
# the surface saturates; from then the surface is held at zero pressure head and the rain beyond
# what the soil takes runs off. Mein & Larson (1973), Green-Ampt under a steady rain: ponding at
# t_p = K psi_f d_theta / (i (i - K)) = 1.367 h, after F_p = i t_p = 2.734 cm; then Green-Ampt
# from F_p. A check of the rain's ponding and its water balance (stored + runoff = rain), not a
# REFERENCES benchmark: docs/VALIDATION.md.
name: rain_ponding
dimension: 2
particles: {dx: 0.005}
gravity: [0, -9.81]
time: {end: 10800, cfl: 0.25, scheme: verlet, dt_max: 10}
domain: {min: [-0.05, -0.05], max: [0.07, 0.3]}
output: {frame_interval: 1800, probe_interval: 60}
phases:
  - name: soil
    model: soil
    porosity: 0.501
    grain_density: 2650
    rigid: true
    law: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
    initial_stress: {model: none}
    blocks: [{min: [0, 0], max: [0.02, 0.25]}]
couplings:
  - model: richards
    between: [soil]
    retention: {model: brooks_corey, air_entry_head: 0.13382, lambda: 1, residual_saturation: 0.02994}
    hydraulic_conductivity: 1.8056e-6
    specific_storage: 1.0e-2
    initial_pressure_head: -0.44606
    rain: [{min: [-1, 0.244], max: [1, 1], intensity: 20}]
walls:
  - {name: left, holds: [soil], slip: free_slip, block: {min: [-0.03, -0.03], max: [0, 0.28], normal: [1, 0]}}
  - {name: right, holds: [soil], slip: free_slip, block: {min: [0.02, -0.03], max: [0.05, 0.28], normal: [-1, 0]}}
  - {name: top, holds: [soil], slip: free_slip, block: {min: [0, 0.25], max: [0.02, 0.28], normal: [0, -1]}}
  - {name: base, holds: [soil], slip: free_slip, block: {min: [0, -0.03], max: [0.02, 0], normal: [0, 1]}}
probes:
  - {name: stored_water, model: field_integral, layer: soil, field: water_content, per_area: 0.02}
  - {name: runoff, model: field_integral, layer: soil, field: runoff, per_area: 0.02}
  - {name: psi_surface, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.244], max: [0.02, 0.25]}
  - {name: psi_base, model: field_mean, layer: soil, field: pressure_head, min: [0, 0], max: [0.02, 0.05]}
results:
  - {name: infiltration_3h_cm, model: change, probe: stored_water, scale: 100}
  - {name: runoff_3h_cm, model: change, probe: runoff, scale: 100}
