# expect: key 'probes.0.model': the probe 'front' is now 'furthest_particle' (the single furthest particle, a water front); a deposit's run-out is 'mass_front' or 'deposit_front'
name: bad
particles: {dx: 0.1}
time: {end: 0.1}
phases:
  - {name: water, model: water, eos: {model: tait, sound_speed: 20}, blocks: [{min: [0, 0], max: [1, 1]}]}
probes:
  - {name: front, model: front, layer: water, axis: x}
