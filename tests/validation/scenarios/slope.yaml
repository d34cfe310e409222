# A sphere at rest on an inclined plane with type C (EPSD) rolling resistance
# (test_rolling_epsd.py). The test tilts the plane, places the sphere at its Hertz overlap and
# chooses the rolling model with --set.
simulation: {duration: 1.2, time_step: {rayleigh_fraction: 0.2}, gravity: [0, 0, -9.81], seed: 1}
materials:
  rubber: {density: 2500, poisson: 0.25, youngs_modulus: 1.0e7}
interactions:
  - {pair: [rubber, rubber], restitution: 0.5, friction: 1.0, rolling_friction: 0.3,
     rolling_model: epsd, rolling_damping: 0.3}
templates:
  ball: {material: rubber, spheres: [{center: [0, 0, 0], radius: 0.01}]}
particles:
  - {template: ball, id: 1, position: [0, 0, 0.01]}
geometries:
  slope: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}, material: rubber}
output: {timeseries_every: 1.0e-2}
