# expect: 61_second_document.yaml:7:1: a second YAML document (after '---'): a case file holds one case
name: bad
particles: {dx: 0.1}
time: {end: 0.1}
phases:
  - {name: water, model: water, eos: {model: tait, sound_speed: 20}, blocks: [{min: [0, 0], max: [1, 1]}]}
---
name: other
