# expect: key 'phases': is required: a list of layers
name: bad
particles: {dx: 0.05}
time: {end: 0.1}
