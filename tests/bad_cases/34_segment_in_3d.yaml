# expect: segment walls are two-dimensional
dimension: 3
name: bad
particles: {dx: 0.05}
time: {end: 0.1}
phases:
  - name: water
    model: water
    eos: {model: tait, sound_speed: 20}
    blocks:
      - {min: [0, 0, 0], max: [0.5, 0.5, 0.5]}
walls:
  - {name: tank, model: dummy, layers: 3, segment: {from: [0.5, 0], to: [0.5, 1]}}
