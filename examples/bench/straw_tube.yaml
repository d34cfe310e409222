# The bonded straw tube workload (issue 6 performance figure): the study's tube as saved by
# examples/straw/tube.yaml (10,313 particles of r = 1 mm, about 21,600 intact bonds), standing in
# its mould on the floor, 3,000 steps. `make bench-straw` (scripts/bench-straw) builds the tube into
# build/bench/straw_tube first when it is missing (about 2 minutes on 2 cores).
simulation: {duration: 0.03327, time_step: 1.1092442997758268e-05, gravity: [0, 0, -9.81], seed: 1}
materials:
  straw: {density: 470, poisson: 0.4, shear_modulus: 1.7e6}
  steel: {density: 7850, poisson: 0.3, shear_modulus: 7.9e10}
interactions:
  - pair: [straw, straw]
    restitution: 0.663
    friction: 0.226
    rolling_friction: 0.119
    bond: {normal_stiffness: 9.361e7, shear_stiffness: 9.845e7, critical_normal_stress: 1.0e8,
           critical_shear_stress: 1.0e8, radius: 0.001, contact_radius: 0.001}
  - {pair: [straw, steel], restitution: 0.663, friction: 0.226, rolling_friction: 0.119}
templates:
  straw: {material: straw, spheres: [{center: [0, 0, 0], radius: 0.001}]}
particles: {file: ../../build/bench/straw_tube/final.csv, bonds: ../../build/bench/straw_tube/bonds.csv,
            template: straw}
geometries:
  floor: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}, material: steel}
  mould: {cylinder: {center: [0, 0, 0.07], axis: [0, 0, 1], radius: 0.03, length: 0.14}, material: steel}
output: {timeseries_every: 0.01, vtk_every: 0}
