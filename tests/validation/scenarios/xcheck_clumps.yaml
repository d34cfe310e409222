# The study's two clump shapes (docs/crosscheck.md "Clumps") made by a static factory in a small
# steel bin, and one single sphere of a list beside them: test_xcheck_clumps.py exports it
# (particletemplate/multisphere + insert/pack, the sphere in data.clod) and lets both fall
# freely for 0.02 s, before any body reaches the floor (the fill starts 10 mm above it).
simulation: {duration: 0.02, time_step: 4.0e-6, gravity: [0, 0, -9.81], seed: 3}
materials:
  soil:  {density: 1300, poisson: 0.37, shear_modulus: 1.0e8}
  steel: {density: 7850, poisson: 0.30, youngs_modulus: 2.0e11}
interactions:
  - {pair: [soil, soil],  restitution: 0.336, friction: 0.212, rolling_friction: 0, rolling_model: none}
  - {pair: [soil, steel], restitution: 0.112, friction: 0.252, rolling_friction: 0, rolling_model: none}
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
  ball: {material: soil, spheres: [{center: [0, 0, 0], radius: 0.002}]}
particles:
  - {template: ball, position: [0.01, 0.01, 0.005]}
geometries:
  bin: {box: {min: [0, 0, 0], max: [0.04, 0.02, 0.06], open_top: true}, material: steel}
  fill: {box: {min: [0, 0, 0.01], max: [0.04, 0.02, 0.06]}, virtual: true}
factories:
  - {name: fill, region: fill, templates: {long2: 0.5, triple3: 0.5}, count: 100, max_attempts: 500,
     size: {distribution: fixed, value: 0.98}}
output: {timeseries_every: 0.002}
