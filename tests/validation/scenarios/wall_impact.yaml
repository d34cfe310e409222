# One sphere against a plane wall (test_restitution.py, test_oblique_impact.py): no gravity. The
# tests set the restitution, friction and the velocity with --set.
simulation: {duration: 1.0e-3, time_step: 5.0e-7, gravity: [0, 0, 0], seed: 1}
materials:
  glass: {density: 2500, poisson: 0.25, youngs_modulus: 1.0e9}
interactions:
  - {pair: [glass, glass], restitution: 0.5, friction: 0.0, rolling_friction: 0.0, rolling_model: none}
templates:
  ball: {material: glass, spheres: [{center: [0, 0, 0], radius: 0.01}]}
particles:
  - {template: ball, id: 1, position: [0, 0, 0.01001], velocity: [0, 0, -1.0]}
geometries:
  floor: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}, material: glass}
output: {timeseries_every: 1.0e-5}
