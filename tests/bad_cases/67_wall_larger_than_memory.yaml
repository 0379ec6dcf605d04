# expect: key 'walls.0.block.max': the case would need about
name: bad
particles: {dx: 1.0e-5, max: 1.0e12}
time: {end: 0.1}
phases:
  - name: water
    model: water
    eos: {model: tait, sound_speed: 20}
    blocks:
      - {min: [0, 0], max: [0.001, 0.001]}
walls:
  - {name: base, block: {min: [-1, -1], max: [1, 0], normal: [0, 1]}}
