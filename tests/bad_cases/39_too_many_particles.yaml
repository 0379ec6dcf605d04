# expect: key 'phases.0.blocks.0.max': the blocks would make more than 50000000 particles at dx = 0.000050 (raise particles.max)
name: bad
particles: {dx: 0.00005}
time: {end: 0.1}
phases:
  - name: water
    model: water
    eos: {model: tait, sound_speed: 20}
    blocks:
      - {min: [0, 0], max: [0.5, 0.5]}
walls:
  - {name: tank, model: dummy, layers: 3, box: {min: [0, 0], max: [1, 1], open: [top]}}
