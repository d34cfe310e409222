# A bed of spheres poured onto a plane floor between frictionless side walls (test_settled_bed.py).
# The side walls are a box whose own floor lies below the floor plane, out of reach, so the floor
# plane alone carries the weight. The test writes the particle file (a lattice above the floor).
simulation: {duration: 2.0, time_step: {rayleigh_fraction: 0.2}, gravity: [0, 0, -9.81], seed: 1}
materials:
  bead: {density: 2500, poisson: 0.25, youngs_modulus: 1.0e7}
  steel: {density: 7800, poisson: 0.3, youngs_modulus: 2.0e8}
  slick: {density: 7800, poisson: 0.3, youngs_modulus: 2.0e8}
interactions:
  - {pair: [bead, bead], restitution: 0.3, friction: 0.3, rolling_friction: 0.05}
  - {pair: [bead, steel], restitution: 0.3, friction: 0.3, rolling_friction: 0.05}
  - {pair: [bead, slick], restitution: 0.3, friction: 0.0, rolling_friction: 0.0, rolling_model: none}
templates:
  ball: {material: bead, spheres: [{center: [0, 0, 0], radius: 0.004}]}
particles: {file: bed.csv, template: ball}
geometries:
  floor: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}, material: steel}
  sides: {box: {min: [0, 0, -0.01], max: [0.08, 0.08, 0.2], open_top: true}, material: slick}
output: {timeseries_every: 0.01}
