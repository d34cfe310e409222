# The plain half of the opener bench (scripts/bench-opener): the bench's clump bed with the disk's
# slot cut (opener_bed.yaml, without the opener), 5,000 steps of 4e-6 s. The cost of the opener is
# the ratio of this run's body-steps/s to opener_bed.yaml's, measured interleaved.
simulation: {duration: 0.02, time_step: 4.0e-6, gravity: [0, 0, -9.81], seed: 1, skin: 4.0e-4}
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
particles:
  - {file: ../../build/bench/opener_bed/slotted.csv, template: long2, only_template: true}
  - {file: ../../build/bench/opener_bed/slotted.csv, template: triple3, only_template: true}
geometries:
  bin: {box: {min: [0, 0, 0], max: [0.30, 0.05, 0.10], open_top: true}, material: steel}
output: {timeseries_every: 0.005, vtk_every: 0.0}
