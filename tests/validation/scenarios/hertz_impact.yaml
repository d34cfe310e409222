# Two identical elastic spheres meet head-on (test_hertz_impact.py): no friction, no damping
# (restitution 1), no gravity. The test sets the time step and the sampling to a small fraction of
# the Hertz contact time.
simulation: {duration: 6.0e-4, time_step: 1.6e-7, gravity: [0, 0, 0], seed: 1}
materials:
  glass: {density: 2500, poisson: 0.25, youngs_modulus: 1.0e9}
interactions:
  - {pair: [glass, glass], restitution: 1.0, friction: 0.0, rolling_friction: 0.0, rolling_model: none}
templates:
  ball: {material: glass, spheres: [{center: [0, 0, 0], radius: 0.01}]}
particles:
  - {template: ball, id: 1, position: [-0.01001, 0, 0], velocity: [0.5, 0, 0]}
  - {template: ball, id: 2, position: [0.01001, 0, 0], velocity: [-0.5, 0, 0]}
output: {timeseries_every: 1.6e-7}
