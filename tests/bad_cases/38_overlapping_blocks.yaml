# expect: key 'phases.0.blocks.1.min': this block overlaps an earlier block: particles would sit on top of each other
name: bad
particles: {dx: 0.05}
time: {end: 0.1}
phases:
  - name: water
    model: water
    eos: {model: tait, sound_speed: 20}
    blocks:
      - {min: [0, 0], max: [0.5, 0.5]}
      - {min: [0.25, 0.25], max: [0.75, 0.75]}
walls:
  - {name: tank, model: dummy, layers: 3, box: {min: [0, 0], max: [1, 1], open: [top]}}
