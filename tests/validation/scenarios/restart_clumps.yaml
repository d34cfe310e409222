# test_restart.py: the study's cohesive soil clumps (JKR, rolling friction) poured into a bin
# (clumps, JKR, factories mid-pour).
simulation: {duration: 0.08, time_step: {rayleigh_fraction: 0.2}, gravity: [0, 0, -9.81], seed: 7}
materials:
  soil:  {density: 1300, poisson: 0.37, shear_modulus: 1.0e6}
  steel: {density: 7850, poisson: 0.30, youngs_modulus: 2.0e8}
interactions:
  - {pair: [soil, soil], restitution: 0.336, friction: 0.212, rolling_friction: 0.417,
     cohesion: {model: jkr, surface_energy: 0.74}}
  - {pair: [soil, steel], restitution: 0.112, friction: 0.252, rolling_friction: 0.157}
templates:
  long2:
    material: soil
    spheres:
      - {center: [ 0.0005, 0, 0], radius: 0.002}
      - {center: [-0.0005, 0, 0], radius: 0.002}
  triple3:
    material: soil
    spheres:
      - {center: [ 0.0,      0.0,     0], radius: 0.002}
      - {center: [-0.00071,  0.00041, 0], radius: 0.002}
      - {center: [-0.00071, -0.00041, 0], radius: 0.002}
geometries:
  bin: {box: {min: [0, 0, 0], max: [0.05, 0.03, 0.1], open_top: true}, material: steel}
  fill: {box: {min: [0.003, 0.003, 0.02], max: [0.047, 0.027, 0.06]}, virtual: true}
factories:
  - name: pour
    region: fill
    templates: {long2: 0.5, triple3: 0.5}
    total_mass: 0.02
    rate: 0.5
    velocity: [0, 0, -0.5]
    size: {distribution: normal, mean: 0.98, std: 0.379, min: 0.827, max: 1.25}
    max_attempts: 100
output: {timeseries_every: 0.002}
