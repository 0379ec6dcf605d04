# Srivastava & Yeh (1991) 1D transient infiltration (REFERENCES 5): a rigid Gardner soil column
# L = 1 m above a water table, K = Ks exp(alpha psi), theta = theta_r + (theta_s - theta_r)
# exp(alpha psi), alpha = 0.1 1/cm, Ks = 1 cm/h, theta_s = 0.40 (the porosity), theta_r = 0.06
# (S_r = 0.15); steady under a top flux qA = 0.1 cm/h, then qB = 0.9 cm/h from t = 0. Scored on the
# pressure head at z = 100, 75, 50, 25, 10 cm at 10, 20 and 40 h (0.3 cm).
# The soil below z = 0 is the saturated ground under the water table: held at the total head 0.
# The initial profile is the steady one, exp(alpha psi) = qA/Ks + (1 - qA/Ks) exp(-alpha z). The
# rain enters the surface row (an inflow zone) under an impermeable top wall, so that the surface
# particles have the wall's mirror images above them; the sides are impermeable walls. The probes
# average the rows around each height (the surface: the top row, dx/2 below it). dx = 5 mm (at
# 1 cm and 2.5 mm within the tolerance too: docs/VALIDATION.md).
name: infiltration_srivastava_yeh
dimension: 2
particles: {dx: 0.005}
gravity: [0, -9.81]
time: {end: 144000, cfl: 0.25, scheme: verlet, dt_max: 1000}
domain: {min: [-0.1, -0.2], max: [0.2, 1.2]}
output: {frame_interval: 7200, probe_interval: 600}
phases:
  - name: soil
    model: soil
    porosity: 0.40
    grain_density: 2650
    rigid: true
    law: {model: linear_elastic, young_modulus: 1.0e7, poisson_ratio: 0.3}
    initial_stress: {model: none}
    # 3 cm of saturated ground under the water table, the column 0..1 m
    blocks: [{min: [0, -0.03], max: [0.02, 1.0]}]
couplings:
  - model: richards
    between: [soil]
    retention: {model: gardner, alpha: 10, residual_saturation: 0.15}
    hydraulic_conductivity: 2.7778e-6
    initial_pressure_head:
      [[0.00, 0.00000], [0.01, -0.00895], [0.02, -0.01781], [0.03, -0.02656],
      [0.04, -0.03520], [0.05, -0.04371], [0.06, -0.05210], [0.07, -0.06034],
      [0.08, -0.06844], [0.09, -0.07638], [0.10, -0.08414], [0.11, -0.09173],
      [0.12, -0.09914], [0.13, -0.10634], [0.14, -0.11334], [0.15, -0.12013],
      [0.16, -0.12669], [0.17, -0.13302], [0.18, -0.13912], [0.19, -0.14498],
      [0.20, -0.15060], [0.21, -0.15596], [0.22, -0.16108], [0.23, -0.16595],
      [0.24, -0.17057], [0.25, -0.17494], [0.26, -0.17907], [0.27, -0.18296],
      [0.28, -0.18661], [0.29, -0.19003], [0.30, -0.19323], [0.35, -0.20622],
      [0.40, -0.21500], [0.45, -0.22073], [0.50, -0.22437], [0.55, -0.22665],
      [0.60, -0.22805], [0.65, -0.22891], [0.70, -0.22944], [0.75, -0.22976],
      [0.80, -0.22996], [0.85, -0.23008], [0.90, -0.23015], [0.95, -0.23019],
      [1.00, -0.23022]]
    held: [{min: [-1, -1], max: [1, 0.0], head: 0}]
    inflow: [{min: [-1, 0.995], max: [1, 2], flux: 2.5e-6}]
walls:
  - {name: left, holds: [soil], slip: free_slip, block: {min: [-0.06, -0.09], max: [0, 1.06], normal: [1, 0]}}
  - {name: right, holds: [soil], slip: free_slip, block: {min: [0.02, -0.09], max: [0.08, 1.06], normal: [-1, 0]}}
  - {name: top, holds: [soil], slip: free_slip, block: {min: [0, 1.0], max: [0.02, 1.06], normal: [0, -1]}}
probes:
  - {name: psi_100, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.990], max: [0.02, 1.010]}
  - {name: psi_75, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.740], max: [0.02, 0.760]}
  - {name: psi_50, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.490], max: [0.02, 0.510]}
  - {name: psi_25, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.240], max: [0.02, 0.260]}
  - {name: psi_10, model: field_mean, layer: soil, field: pressure_head, min: [0, 0.090], max: [0.02, 0.110]}
results:
  - {name: pressure_head_100cm_40h, model: mean, probe: psi_100, from: 143000, to: 145000, scale: 100}
