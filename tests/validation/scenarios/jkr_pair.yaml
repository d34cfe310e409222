# Two cohesive (JKR) spheres in contact, pulled apart along x (test_jkr.py). The spheres are so
# dense that the JKR impulse cannot change their speed (the relative speed stays constant: a
# pull at constant speed), restitution 1 (no damping, so the force is the JKR curve itself) and no
# gravity. The test sets the start overlap and the speeds with --set.
simulation: {duration: 0.005, time_step: 1.0e-6, gravity: [0, 0, 0], seed: 1}
materials:
  rubber: {density: 1.0e12, poisson: 0.3, youngs_modulus: 1.0e7}
interactions:
  - {pair: [rubber, rubber], restitution: 1.0, friction: 0.5,
     cohesion: {model: jkr, surface_energy: 0.5}}
templates:
  ball: {material: rubber, spheres: [{center: [0, 0, 0], radius: 0.005}]}
particles:
  - {template: ball, id: 1, position: [-0.005, 0, 0], velocity: [-1.0e-3, 0, 0]}
  - {template: ball, id: 2, position: [0.005, 0, 0], velocity: [1.0e-3, 0, 0]}
output: {timeseries_every: 1.0e-6}
