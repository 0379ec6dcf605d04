# expect: key 'water.eos.sound_speed': is required
name: bad
particles: {dx: 0.05}
time: {end: 0.1}
phases:
  - name: water
    model: water
    eos: {model: tait}
    blocks:
      - {min: [0, 0], max: [0.5, 0.5]}
walls:
  - {name: tank, model: dummy, layers: 3, box: {min: [0, 0], max: [1, 1], open: [top]}}
