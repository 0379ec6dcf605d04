# expect: key 'walls.0.refinement': a refined block needs a normal along one axis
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
  - {name: base, refinement: 2, block: {min: [-0.1, -0.1], max: [0.6, 0]}}
