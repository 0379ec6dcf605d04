# expect: key 'walls.0.refinement': only block walls are refined
name: bad
particles: {dx: 0.05}
time: {end: 0.1}
phases:
  - name: water
    model: water
    eos: {model: tait, sound_speed: 20}
    blocks:
      - {min: [0, 0], max: [0.5, 0.5]}
walls:
  - {name: tank, refinement: 2, box: {min: [0, 0], max: [1, 1], open: [top]}}
