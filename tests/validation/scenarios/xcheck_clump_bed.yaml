# The clump bed of the LIGGGHTS cross-check (crosscheck/xcheck_clump_bed.py, docs/crosscheck.md
# "Clumps"): the study's two soil clump shapes (STUDY.md section 3: long 2-sphere and 3-sphere,
# 50 / 50 by number) at the study's mean scale 0.98, the study's soil density and Poisson ratio
# and its soil-soil and soil-steel restitution and friction, Hertz-Mindlin without rolling
# friction (the study's type A rolling and JKR are outside the export), a shear modulus of 1e7 Pa
# (a tenth of the study's, for a step of 2e-5 s: 0.27 of the Rayleigh step; the case must fit in
# make crosscheck), poured by a static factory over the last 100 mm of a 260 x 30 mm steel bin
# (floor and sides apart, to measure the floor load), settled (the bed slopes down into the empty
# part); then an opener disk (60 mm; its STL written by the test with `clod opener`, set with
# --set), at rest in the empty part, rolls without slip (0.3 m/s, 0.3 / 0.03 = 10 rad/s) into the
# bed, its lowest point 10 mm above the floor; its leading edge reaches x = 0 at t = 0.25 s. (A
# first version let the disk enter through the bin's end wall: the clumps caught between the two
# meshes blew up in LIGGGHTS.)
simulation: {duration: 0.45, time_step: 2.0e-5, gravity: [0, 0, -9.81], seed: 1}
materials:
  soil:  {density: 1300, poisson: 0.37, shear_modulus: 1.0e7}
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
geometries:
  floor: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}, material: steel}
  sides: {box: {min: [-0.16, 0, -0.01], max: [0.1, 0.03, 0.08], open_top: true}, material: steel}
  disk:
    mesh: {file: disk.stl, translate: [-0.097, 0.015, 0.04]}
    material: steel
    motion:
      - {translate: {velocity: [0.3, 0, 0]}}
      - {rotate: {axis: [0, 1, 0], center: [-0.097, 0.015, 0.04], angular_velocity: 10.0}}
  fill: {box: {min: [0, 0, 0.002], max: [0.1, 0.03, 0.06]}, virtual: true}
factories:
  - {name: pour, region: fill, templates: {long2: 0.5, triple3: 0.5}, count: 800, max_attempts: 1000,
     size: {distribution: fixed, value: 0.98}}
output: {timeseries_every: 0.001}
