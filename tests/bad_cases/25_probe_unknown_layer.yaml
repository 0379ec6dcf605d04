# expect: key 'probes.0.layer': no layer named 'watr' (did you mean 'water'?)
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
  - {name: tank, model: dummy, layers: 3, box: {min: [0, 0], max: [1, 1], open: [top]}}
probes:
  - {name: p, model: pressure, layer: watr, at: [0.2, 0.1]}
