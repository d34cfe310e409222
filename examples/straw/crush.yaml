# The straw tube crushed across its diameter between two steel plates (the classic stalk
# compression test): the tube saved by examples/straw/tube.yaml is laid down (its axis along y)
# on the anvil, and the ram comes down at 0.2 m/s (the study's cutting speed) by 20 mm. The broken
# percentage of the bonds (timeseries.csv bonds_broken, summary.json bonds) grows with the ram's
# travel (ram.fz is the crushing force).
#
#   clod run examples/straw/tube.yaml --out results/straw_tube
#   clod run examples/straw/crush.yaml --out results/straw_crush
#
# Another tube: --set particles.file=DIR/final.csv particles.bonds=DIR/bonds.csv, and
# particles.translate=[0, length/2, outer radius] to lay it on the anvil.
simulation: {duration: 0.1, time_step: {rayleigh_fraction: 0.2}, gravity: [0, 0, -9.81], seed: 1}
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
particles:
  # Standing tube (axis z from 0 to 50 mm, outer radius 30 mm) turned 90 degrees about x (its axis
  # then runs along -y) and moved so that it lies on the anvil, centred on y = 0.
  file: ../../results/straw_tube/final.csv
  bonds: ../../results/straw_tube/bonds.csv
  template: straw
  rotate: [90, 0, 0]
  translate: [0, 0.025, 0.030]
geometries:
  anvil: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}, material: steel}
  ram:
    plane: {point: [0, 0, 0.0605], normal: [0, 0, -1], size: [0.08, 0.08]}
    as_mesh: true
    material: steel
    motion: [{translate: {velocity: [0, 0, -0.2]}}]
output: {timeseries_every: 0.0025, vtk_every: 0.01}
