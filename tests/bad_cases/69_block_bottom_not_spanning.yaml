# expect: key 'phases.0.blocks.0.bottom': must span the block's x range, from min to max
name: bad
particles: {dx: 0.05}
time: {end: 0.1}
phases:
  - name: water
    model: water
    eos: {model: tait, sound_speed: 20}
    blocks:
      - {min: [0, 0], max: [1, 0.5], bottom: [[0, 0], [0.5, 0.5]]}
walls:
  - {name: tank, model: dummy, layers: 3, box: {min: [0, 0], max: [1, 1], open: [top]}}
