# expect: 60_duplicate_key.yaml:6:3: key 'time.end' is given twice (first at line 5)
name: bad
particles: {dx: 0.1}
time:
  end: 0.1
  end: 0.2
phases:
  - {name: water, model: water, eos: {model: tait, sound_speed: 20}, blocks: [{min: [0, 0], max: [1, 1]}]}
