# Makes the clump bench bed (scripts/bench-clumps): 10,000 soil clumps of the study (half 2-sphere,
# half 3-sphere, scale from the truncated normal 0.98 / 0.379 / [0.827, 1.25]) placed at random in
# and above the study's 300 x 50 x 100 mm bin, then settled for 0.08 s under a strong gravity
# (40 m/s^2, to settle in fewer steps). Its final.csv is the bed of clump_bed.yaml.
simulation: {duration: 0.08, time_step: 4.0e-6, gravity: [0, 0, -40], seed: 11}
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
  fill: {box: {min: [0, 0, 0], max: [0.30, 0.05, 0.18]}, virtual: true}
factories:
  - {name: fill, region: fill, templates: {long2: 0.5, triple3: 0.5}, count: 10000, max_attempts: 500,
     size: {distribution: normal, mean: 0.98, std: 0.379, min: 0.827, max: 1.25}}
output: {timeseries_every: 0.005, vtk_every: 0.0}
