# expect: 8:42: key 'probes.0.layer': layer 'water' keeps no energy record (a soil layer does)
name: bad
particles: {dx: 0.02}
time: {end: 0.1}
phases:
  - {name: water, model: water, eos: {model: tait, sound_speed: 20}, blocks: [{min: [0, 0], max: [0.1, 0.1]}]}
probes:
  - {name: energy, model: energy, layer: water, term: kinetic}
