# A sphere rolling without slip on a plane floor under gravity, slowed by standard (type A)
# rolling friction (test_rolling_friction.py). The test places it at its equilibrium overlap and
# sets v0 and w0 = v0/R with --set.
simulation: {duration: 1.0, time_step: {rayleigh_fraction: 0.2}, gravity: [0, 0, -9.81], seed: 1}
materials:
  rubber: {density: 2500, poisson: 0.25, youngs_modulus: 1.0e7}
interactions:
  - {pair: [rubber, rubber], restitution: 0.5, friction: 0.5, rolling_friction: 0.1,
     rolling_model: standard}
templates:
  ball: {material: rubber, spheres: [{center: [0, 0, 0], radius: 0.01}]}
particles:
  - {template: ball, id: 1, position: [0, 0, 0.01], velocity: [0.5, 0, 0], angular_velocity: [0, 50, 0]}
geometries:
  floor: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}, material: rubber}
output: {timeseries_every: 1.0e-3}
