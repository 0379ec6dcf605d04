# expect: key 'walls.0.block.max': the wall is 1 row (0.05 m) thick across its face; the kernel's support (2h = 2.6 dx) needs 2 rows at dx = 0.05: make it at least 0.1 m thick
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
  - {name: base, block: {min: [0, -0.05], max: [0.5, 0], normal: [0, 1]}}
