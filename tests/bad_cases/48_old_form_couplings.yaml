# expect: key 'couplings': is a list now; write
name: bad
particles: {dx: 0.05}
time: {end: 0.1}
phases:
  - name: water
    model: water
    eos: {model: tait, sound_speed: 20}
    blocks:
      - {min: [0, 0], max: [0.5, 0.5]}
couplings:
  seepage: {model: darcy, hydraulic_conductivity: 1.0e-3}
