# expect: key 'walls.0.layers': the wall is 2 rows (0.1 m) thick across its face; the kernel's support (2h = 4 dx) needs 3 rows
name: bad
particles: {dx: 0.05}
kernel: {h_over_dx: 2.0}
time: {end: 0.1}
phases:
  - name: water
    model: water
    eos: {model: tait, sound_speed: 20}
    blocks:
      - {min: [0, 0], max: [0.5, 0.5]}
walls:
  - {name: tank, layers: 2, box: {min: [0, 0], max: [1, 1], open: [top]}}
