# A block of bonded straw grains (simple cubic, 6 bonds a grain) thrown onto a steel floor so that
# bonds break; the particle file is written by tests/validation/test_bond_determinism.py.
simulation: {duration: 2.0e-3, time_step: {rayleigh_fraction: 0.1}, gravity: [0, 0, -9.81]}
materials:
  straw: {density: 470, poisson: 0.4, shear_modulus: 1.7e6}
  steel: {density: 7800, poisson: 0.3, shear_modulus: 7.0e10}
interactions:
  - {pair: [straw, straw], restitution: 0.663, friction: 0.226, rolling_friction: 0.119,
     bond: {normal_stiffness: 9.361e7, shear_stiffness: 9.845e7, critical_normal_stress: 1.0e4,
            critical_shear_stress: 1.0e4, radius_scale: 1.0, contact_radius: 1.05e-3}}
  - {pair: [straw, steel], restitution: 0.663, friction: 0.226, rolling_friction: 0.119}
templates:
  grain: {material: straw, spheres: [{center: [0, 0, 0], radius: 1.0e-3}]}
particles: {file: block.csv, template: grain}
geometries:
  floor: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}, material: steel}
output: {timeseries_every: 1.0e-4}
