# expect: key 'loads.0.model': unknown load model 'surface_pressure'
name: bad
particles: {dx: 0.1}
time: {end: 0.1}
phases:
  - {name: soil, model: soil, density: 2000, law: {model: linear_elastic, young_modulus: 1.0e6},
     blocks: [{min: [0, 0], max: [1, 1]}]}
loads:
  - {name: plate, model: surface_pressure, layer: soil}
