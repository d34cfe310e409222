# The study's soil clumps (examples/templates/soil.yaml) made by factories in the study's open
# 300 x 50 x 100 mm steel bin; test_factories.py switches factories on and off with --set.
simulation: {duration: 1.0e-5, time_step: 4.0e-6, gravity: [0, 0, -9.81], seed: 3}
materials:
  soil:  {density: 1300, poisson: 0.37, shear_modulus: 1.0e8}
  steel: {density: 7850, poisson: 0.30, youngs_modulus: 2.0e11}
interactions:
  - {pair: [soil, soil],  restitution: 0.336, friction: 0.212, rolling_friction: 0.417}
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
  bin: {box: {min: [0, 0, 0], max: [0.30, 0.05, 0.10], open_top: true}, material: steel}
  lid: {rectangle: {center: [0.15, 0.025, 0.095], size: [0.295, 0.045], normal: [0, 0, -1]}, virtual: true}
  tall: {box: {min: [0, 0, 0], max: [0.30, 0.05, 0.25]}, virtual: true}
  corner: {box: {min: [0.01, 0.01, 0.01], max: [0.02, 0.02, 0.02]}, virtual: true}
factories:
  - name: fill
    region: tall
    templates: {long2: 0.5, triple3: 0.5}
    total_mass: 0.55
    velocity: [0, 0, 0]
    size: {distribution: normal, mean: 0.98, std: 0.379, min: 0.827, max: 1.25}
    max_attempts: 200
output: {timeseries_every: 1.0e-3, vtk_every: 0.0}
