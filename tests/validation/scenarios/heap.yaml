# A column of spheres of two sizes collapses into a heap on a rough floor, with type C rolling
# resistance (test_heap_slow.py); the test writes the particle files and sets the surface energy.
simulation: {duration: 0.7, time_step: {rayleigh_fraction: 0.2}, gravity: [0, 0, -9.81], seed: 1}
materials:
  soil: {density: 2500, poisson: 0.3, shear_modulus: 5.0e6}
interactions:
  - {pair: [soil, soil], restitution: 0.3, friction: 0.5, rolling_friction: 0.3,
     rolling_model: epsd, cohesion: {model: jkr, surface_energy: 0.0}}
templates:
  small: {material: soil, spheres: [{center: [0, 0, 0], radius: 0.0018}]}
  large: {material: soil, spheres: [{center: [0, 0, 0], radius: 0.0022}]}
particles:
  - {file: small.csv, template: small}
  - {file: large.csv, template: large}
geometries:
  floor: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}, material: soil}
output: {timeseries_every: 0.01}
