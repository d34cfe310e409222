# A valid scenario that loads two bonded straw grains and their bond from files written by
# tests/validation/test_bad_input_bond_file.py, which spoils the bond file one thing at a time.
simulation: {duration: 1.0e-5, time_step: 1.0e-6, gravity: [0, 0, 0]}
materials:
  straw: {density: 470, poisson: 0.4, shear_modulus: 1.7e6}
interactions:
  - pair: [straw, straw]
    restitution: 0.663
    friction: 0.226
    bond: {normal_stiffness: 9.361e7, shear_stiffness: 9.845e7, critical_normal_stress: 1.0e8,
           critical_shear_stress: 1.0e8, radius_scale: 1.0, contact_radius: 1.05e-3}
templates:
  grain: {material: straw, spheres: [{center: [0, 0, 0], radius: 1.0e-3}]}
particles:
  - file: grains.csv
    template: grain
    bonds: bonds.csv
output: {timeseries_every: 1.0e-6}
