# 1D infiltration into a rigid unsaturated column (REFERENCES 5): L = 1 m, no gravity, n = 0.3,
# k = 5e-3 m/s (k_r = 1), linear retention S = 1 - a_v s with a_v = 1e-4 1/Pa (a = a_v gamma_w =
# 0.981 per metre of suction head), initial suction 5 kPa (0.5097 m), s = 0 held at the top from
# t = 0 (a drained face on the top wall), no flux at the base or the sides (impermeable walls). The pressure head follows the Terzaghi-type series with
# C = k / (n gamma_w a_v) = 0.0170 m^2/s, Tv = C t / L^2.
name: infiltration_linear
dimension: 2
particles: {dx: 0.02}
gravity: [0, 0]
time: {end: 30, cfl: 0.25, scheme: verlet, dt_max: 1}
domain: {min: [-0.1, -0.1], max: [0.2, 1.2]}
output: {frame_interval: 5, probe_interval: 0.5}
phases:
  - name: soil
    model: soil
    porosity: 0.3
    grain_density: 2650
    rigid: true
    law: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
    initial_stress: {model: none}
    blocks: [{min: [0, 0], max: [0.1, 1.0]}]
couplings:
  - model: richards
    between: [soil]
    retention: {model: linear, slope: 0.981}
    hydraulic_conductivity: 5.0e-3
    initial_pressure_head: -0.5097
    faces: [{wall: top, pressure_head: 0}]
walls:
  - {name: left, holds: [soil], slip: free_slip, block: {min: [-0.06, -0.06], max: [0, 1.06], normal: [1, 0]}}
  - {name: right, holds: [soil], slip: free_slip, block: {min: [0.1, -0.06], max: [0.16, 1.06], normal: [-1, 0]}}
  - {name: top, holds: [soil], slip: free_slip, block: {min: [0, 1.0], max: [0.1, 1.06], normal: [0, -1]}}
  - {name: base, holds: [soil], slip: free_slip, block: {min: [0, -0.06], max: [0.1, 0], normal: [0, 1]}}
probes:
  - {name: psi_00, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.00], max: [0.1, 0.10]}
  - {name: psi_01, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.10], max: [0.1, 0.20]}
  - {name: psi_02, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.20], max: [0.1, 0.30]}
  - {name: psi_03, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.30], max: [0.1, 0.40]}
  - {name: psi_04, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.40], max: [0.1, 0.50]}
  - {name: psi_05, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.50], max: [0.1, 0.60]}
  - {name: psi_06, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.60], max: [0.1, 0.70]}
  - {name: psi_07, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.70], max: [0.1, 0.80]}
  - {name: psi_08, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.80], max: [0.1, 0.90]}
  - {name: psi_09, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.90], max: [0.1, 1.00]}
