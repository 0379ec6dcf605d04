# Green-Ampt ponded infiltration (REFERENCES 5): K = 0.65 cm/h, wetting-front suction head
# psi_f = 16.7 cm, d_theta = 0.340 (the textbook silt loam: effective porosity 0.486, initial
# S_e = 0.3); F - psi_f d_theta ln(1 + F / (psi_f d_theta)) = K t gives F = 1.469, 2.144, 3.166,
# 4.754 cm at 0.25, 0.5, 1 and 2 h. Green and Ampt's sharp front is the limit of a soil that wets
# saturated behind it: here a rigid Brooks-Corey soil (lambda = 1) whose capillary drive from
# the initial state, the integral of k_r over the suction head, is psi_f: h_b (1 + (1 - S_e,i^4)
# / 4) = 16.7 cm, so h_b = 13.382 cm, and the initial suction head h_b / S_e,i = 44.606 cm. The
# total porosity 0.501 with S_r = 0.015 / 0.501 keeps theta_s - theta_r = 0.486. A pond of no
# depth on the surface from t = 0 (the top wall's face held at pressure head 0), impermeable
# sides and base; 25 cm deep, so that the front (14 cm down at 2 h) never feels the base.
# Behind the front the soil is saturated below its air entry, where the storage S_s = 1e-2 1/m
# sets the pressure head. F is the water the column gained, over its width. An implicit
# finite-difference Richards solve of the same soil lies 0.7-1.4 % below Green-Ampt at dz =
# 0.5 mm (docs/VALIDATION.md). The walls are 3 rows thick at dx = 1 cm, the kernel's reach.
name: green_ampt
dimension: 2
particles: {dx: 0.005}
gravity: [0, -9.81]
time: {end: 7200, cfl: 0.25, scheme: verlet, dt_max: 10}
domain: {min: [-0.05, -0.05], max: [0.07, 0.3]}
output: {frame_interval: 900, probe_interval: 60}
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
    faces: [{wall: top, pressure_head: 0}]
walls:
  - {name: left, holds: [soil], slip: free_slip, block: {min: [-0.03, -0.03], max: [0, 0.28], normal: [1, 0]}}
  - {name: right, holds: [soil], slip: free_slip, block: {min: [0.02, -0.03], max: [0.05, 0.28], normal: [-1, 0]}}
  - {name: top, holds: [soil], slip: free_slip, block: {min: [0, 0.25], max: [0.02, 0.28], normal: [0, -1]}}
  - {name: base, holds: [soil], slip: free_slip, block: {min: [0, -0.03], max: [0.02, 0], normal: [0, 1]}}
probes:
  - {name: stored_water, model: field_integral, layer: soil, field: water_content, per_area: 0.02}
  - {name: psi_base, model: field_mean, layer: soil, field: pressure_head, min: [0, 0], max: [0.02, 0.05]}
results:
  - {name: infiltration_15min_cm, model: change, probe: stored_water, at: 900, scale: 100}
  - {name: infiltration_30min_cm, model: change, probe: stored_water, at: 1800, scale: 100}
  - {name: infiltration_1h_cm, model: change, probe: stored_water, at: 3600, scale: 100}
  - {name: infiltration_2h_cm, model: change, probe: stored_water, at: 7200, scale: 100}
