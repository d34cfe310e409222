# The moving-mesh bench (scripts/bench-opener, `make bench-opener`): the study's No. 1 disk at 1000x
# (`clod opener --profile no1`, 34,296 triangles, 355.6 mm) rolling through the 10,000 settled
# clumps of clump_bed.yaml as in soil-seeding at 5 km/h: 1.39 m/s forward, 74.8 rpm about its axle
# (rolling without slip), its lowest point 20 mm below the bed's surface (z = 63 mm, the 95th
# percentile of the centres). The clumps in the disk's slot at t = 0 are left out of the bed
# (slotted.csv, written by the script), so the run is a snapshot of steady cutting rather than a
# disk appearing inside the bed. 5,000 steps of 4e-6 s: the disk moves 28 mm.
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
  opener:
    mesh: {file: ../../build/bench/opener_no1.stl, translate: [0.12, 0.025, 0.2204]}
    material: steel
    motion:
      - {translate: {velocity: [1.389, 0, 0]}}
      - {rotate: {axis: [0, 1, 0], center: [0.12, 0.025, 0.2204], rpm: 74.8}}
output: {timeseries_every: 0.005, vtk_every: 0.0}
