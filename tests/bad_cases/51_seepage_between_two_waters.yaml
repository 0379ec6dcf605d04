# expect: key 'couplings.0.between': a seepage coupling is between one soil (solid) and one fluid layer
name: bad
particles: {dx: 0.05}
time: {end: 0.1}
phases:
  - name: water
    model: water
    eos: {model: tait, sound_speed: 20}
    blocks:
      - {min: [0, 0], max: [0.5, 0.5]}
  - name: lake
    model: water
    eos: {model: tait, sound_speed: 20}
    blocks:
      - {min: [0.5, 0], max: [1.0, 0.5]}
couplings:
  - model: seepage
    between: [water, lake]
    law: {model: darcy, hydraulic_conductivity: 1.0e-3}
