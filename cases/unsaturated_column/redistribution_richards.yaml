# The single-layer twin of redistribution.yaml: the same closed column, soil and retention law,
# Richards' equation on the soil particles (the richards coupling) from the same uniform suction
# head of 0.2 m. Its saturation profile is the layered run's reference (docs/VALIDATION.md).
name: redistribution_richards
dimension: 2
particles: {dx: 0.02}
kernel: {model: cubic_spline, h_over_dx: 1.3}
gravity: [0, -9.81]
time: {end: 3.0, cfl: 0.25, scheme: verlet, dt_max: 0.01}
domain: {min: [-0.2, -0.2], max: [0.3, 0.7]}
output: {frame_interval: 0.5, probe_interval: 0.05}
phases:
  - name: soil
    model: soil
    porosity: 0.3
    grain_density: 2650
    rigid: true
    law: {model: linear_elastic, young_modulus: 10.0e6, poisson_ratio: 0.3}
    initial_stress: {model: none}
    blocks: [{min: [0, 0], max: [0.1, 0.5]}]
couplings:
  - model: richards
    between: [soil]
    retention: {model: linear, slope: 0.981}
    hydraulic_conductivity: 1.0e-2
    initial_pressure_head: -0.2
    # The layered run's saturated storage, n gamma_w / (rho_w c0^2) with its c0 = 40 m/s.
    specific_storage: 1.84e-3
walls:
  - {name: left, holds: [soil], slip: free_slip, block: {min: [-0.06, -0.06], max: [0, 0.56], normal: [1, 0]}}
  - {name: right, holds: [soil], slip: free_slip, block: {min: [0.1, -0.06], max: [0.16, 0.56], normal: [-1, 0]}}
  - {name: top, holds: [soil], slip: free_slip, block: {min: [0, 0.5], max: [0.1, 0.56], normal: [0, -1]}}
  - {name: base, holds: [soil], slip: free_slip, block: {min: [0, -0.06], max: [0.1, 0], normal: [0, 1]}}
probes:
  - {name: water_volume, model: field_integral, layer: soil, field: water_content}
  - {name: S_0, model: field_mean, layer: soil, field: saturation, min: [0, 0.0], max: [0.1, 0.1]}
  - {name: S_1, model: field_mean, layer: soil, field: saturation, min: [0, 0.1], max: [0.1, 0.2]}
  - {name: S_2, model: field_mean, layer: soil, field: saturation, min: [0, 0.2], max: [0.1, 0.3]}
  - {name: S_3, model: field_mean, layer: soil, field: saturation, min: [0, 0.3], max: [0.1, 0.4]}
  - {name: S_4, model: field_mean, layer: soil, field: saturation, min: [0, 0.4], max: [0.1, 0.5]}
  - {name: psi_05, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.04], max: [0.1, 0.06]}
  - {name: psi_15, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.14], max: [0.1, 0.16]}
  - {name: psi_25, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.24], max: [0.1, 0.26]}
  - {name: psi_35, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.34], max: [0.1, 0.36]}
  - {name: psi_45, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.44], max: [0.1, 0.46]}
