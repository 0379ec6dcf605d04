# expect: key 'water': layers are listed under phases: now; write
name: bad
particles: {dx: 0.05}
time: {end: 0.1}
water:
  eos: {model: tait, sound_speed: 20}
  blocks:
    - {min: [0, 0], max: [0.5, 0.5]}
