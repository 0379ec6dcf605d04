# expect: key 'phases.0.wall_slip': 'slippery' is not one of: no_slip, free_slip
name: bad
particles: {dx: 0.05}
time: {end: 0.1}
phases:
  - name: water
    model: water
    wall_slip: slippery
    eos: {model: tait, sound_speed: 20}
    blocks:
      - {min: [0, 0], max: [0.5, 0.5]}
walls:
  - {name: tank, model: dummy, layers: 3, box: {min: [0, 0], max: [1, 1], open: [top]}}
