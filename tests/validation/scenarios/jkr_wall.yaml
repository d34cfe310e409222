# A sphere on a cohesive (JKR) floor under gravity (test_jkr.py): it is let go touching the floor
# and settles where the JKR force balances its weight.
simulation: {duration: 0.5, time_step: {rayleigh_fraction: 0.2}, gravity: [0, 0, -9.81], seed: 1}
materials:
  rubber: {density: 2500, poisson: 0.3, youngs_modulus: 1.0e7}
interactions:
  - {pair: [rubber, rubber], restitution: 0.3, friction: 0.5,
     cohesion: {model: jkr, surface_energy: 0.2}}
templates:
  ball: {material: rubber, spheres: [{center: [0, 0, 0], radius: 0.005}]}
particles:
  - {template: ball, id: 1, position: [0, 0, 0.005]}
geometries:
  floor: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}, material: rubber}
output: {timeseries_every: 1.0e-3}
