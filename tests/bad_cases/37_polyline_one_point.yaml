# expect: key 'walls.1.polyline.points': a polyline needs at least two points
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
  - {name: pile, model: dummy, layers: 2, polyline: {points: [[0.7, 0.2]]}}
