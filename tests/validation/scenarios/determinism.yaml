# Spheres of two sizes thrown into a box, with friction and rolling friction (test_determinism.py).
# The test writes the two particle files and runs the scenario on 1 and 2 threads.
simulation: {duration: 0.15, time_step: {rayleigh_fraction: 0.2}, gravity: [0, 0, -9.81], seed: 3}
materials:
  soil: {density: 1300, poisson: 0.37, shear_modulus: 4.0e6}
  steel: {density: 7800, poisson: 0.3, youngs_modulus: 2.0e8}
interactions:
  - {pair: [soil, soil], restitution: 0.4, friction: 0.4, rolling_friction: 0.1}
  - {pair: [soil, steel], restitution: 0.5, friction: 0.3, rolling_friction: 0.05}
templates:
  small: {material: soil, spheres: [{center: [0, 0, 0], radius: 0.003}]}
  large: {material: soil, spheres: [{center: [0, 0, 0], radius: 0.0045}]}
particles:
  - {file: small.csv, template: small}
  - {file: large.csv, template: large}
geometries:
  bin: {box: {min: [0, 0, 0], max: [0.1, 0.06, 0.3], open_top: true}, material: steel}
output: {timeseries_every: 0.005}
