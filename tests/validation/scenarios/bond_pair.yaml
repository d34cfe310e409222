# Two straw grains (STUDY.md section 4 values) bonded at t = 0 across a 20 um gap; no gravity.
# tests/validation/test_bonds.py varies velocities, spins, strengths and the contact radius.
simulation: {duration: 4.0e-3, time_step: 1.0e-6, gravity: [0, 0, 0]}
materials:
  straw: {density: 470, poisson: 0.4, shear_modulus: 1.7e6}
interactions:
  - {pair: [straw, straw], restitution: 0.663, friction: 0.226, rolling_friction: 0.0,
     bond: {normal_stiffness: 9.361e7, shear_stiffness: 9.845e7, critical_normal_stress: 1.0e8,
            critical_shear_stress: 1.0e8, radius: 1.0e-3, contact_radius: 1.05e-3}}
templates:
  grain: {material: straw, spheres: [{center: [0, 0, 0], radius: 1.0e-3}]}
particles:
  - {template: grain, position: [-1.01e-3, 0, 0], velocity: [-0.001, 0, 0]}
  - {template: grain, position: [1.01e-3, 0, 0], velocity: [0.001, 0, 0]}
output: {timeseries_every: 1.0e-6}
