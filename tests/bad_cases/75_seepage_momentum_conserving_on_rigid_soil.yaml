# expect: key 'couplings.0.implicit_drag': layer 'soil' is rigid: its velocity is not solved for; give frozen_partner (the water's drag toward the fixed skeleton)
name: bad
particles: {dx: 0.05}
gravity: [0, -9.81]
time: {end: 0.1}
phases:
  - name: water
    model: water
    density: 1000
    eos: {model: tait, sound_speed: 40}
    blocks:
      - {min: [0, 0], max: [0.5, 1.0]}
  - name: soil
    model: soil
    grain_density: 2650
    porosity: 0.3
    rigid: true
    law: {model: linear_elastic, young_modulus: 1.0e7}
    initial_stress: {model: none}
    blocks:
      - {min: [0, 0], max: [0.5, 1.0]}
couplings:
  - model: seepage
    between: [soil, water]
    law: {model: darcy, hydraulic_conductivity: 1.0e-3}
    implicit_drag: momentum_conserving
walls:
  - {name: base, holds: [water, soil], slip: free_slip, block: {min: [0, -0.15], max: [0.5, 0], normal: [0, 1]}}
