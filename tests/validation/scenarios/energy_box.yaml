# An elastic, frictionless gas of spheres in a closed box (test_energy.py): restitution 1, no
# friction, no rolling friction, no gravity. The test writes the particle file (a jittered lattice
# with random velocities) and passes its path with --set particles.file=...
simulation: {duration: 0.068, time_step: {rayleigh_fraction: 0.05}, gravity: [0, 0, 0], seed: 1}
materials:
  glass: {density: 2500, poisson: 0.25, youngs_modulus: 1.0e8}
interactions:
  - {pair: [glass, glass], restitution: 1.0, friction: 0.0, rolling_friction: 0.0, rolling_model: none}
templates:
  ball: {material: glass, spheres: [{center: [0, 0, 0], radius: 0.005}]}
particles: {file: packing.csv, template: ball}
geometries:
  box: {box: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}, material: glass}
output: {timeseries_every: 6.8e-4}
