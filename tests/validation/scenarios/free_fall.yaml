# One sphere in free fall, no geometry (test_free_fall.py).
simulation: {duration: 0.5, time_step: 1.0e-4, gravity: [0, 0, -9.81], seed: 1}
materials:
  glass: {density: 2500, poisson: 0.25, youngs_modulus: 1.0e7}
interactions:
  - {pair: [glass, glass], restitution: 0.5, friction: 0.3}
templates:
  ball: {material: glass, spheres: [{center: [0, 0, 0], radius: 0.01}]}
particles:
  - {template: ball, id: 7, position: [0.1, -0.2, 1.0], velocity: [0.3, -0.1, 2.0]}
output: {timeseries_every: 0.01}
