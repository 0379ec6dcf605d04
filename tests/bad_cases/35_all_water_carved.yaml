# expect: key 'phases.0.blocks': no particle of layer 'water' is left outside the walls
name: bad
particles: {dx: 0.05}
time: {end: 0.1}
phases:
  - name: water
    model: water
    eos: {model: tait, sound_speed: 20}
    blocks:
      - {min: [-0.15, -0.15], max: [-0.05, -0.05]}
walls:
  - {name: tank, model: dummy, layers: 3, box: {min: [0, 0], max: [1, 1], open: [top]}}
