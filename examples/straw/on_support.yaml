# The straw tube laid down on its support (STUDY.md section 4: "the generating core is removed and
# a support plate put in the cavity"): the tube saved by examples/straw/tube.yaml, turned 90
# degrees about x (its axis then runs along y, at z = 32 mm) and hung on a steel plate through its
# cavity: the tube's inner surface rests on the plate's two upper edges, and its outside is 2 mm
# above the ground. The starting point of the straw cutting and seeding experiments.
#
#   clod run examples/straw/tube.yaml --out results/straw_tube
#   clod run examples/straw/on_support.yaml --out results/straw_on_support
#
# Watch bonds_broken in timeseries.csv and the support's load (support.fz = the tube's weight once
# it hangs still): with the study's contact radius (= the particle radius) a bond breaks as soon
# as its two spheres part, and the hanging tube cracks under its own weight; a contact radius of
# 1.1 mm, given when the tube is built and here (--set interactions.0.bond.contact_radius=0.0011),
# holds it (docs/scenario.md, `specimens`).
simulation: {duration: 0.05, time_step: {rayleigh_fraction: 0.2}, gravity: [0, 0, -9.81], seed: 1}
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
  file: ../../results/straw_tube/final.csv
  bonds: ../../results/straw_tube/bonds.csv
  template: straw
  rotate: [90, 0, 0]            # the axis (z, 0 .. 50 mm) turns to -y
  translate: [0, 0.025, 0.032]  # centred on y = 0, the axis at z = 32 mm
geometries:
  ground: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}, material: steel}
  # A 20 mm wide, 4 mm thick plate, longer than the tube, inside the cavity: its upper edges
  # (x = +-10 mm) 1 mm inside the inner surface (R_i = 20 mm from the axis meets x = 10 mm at
  # sqrt(20^2 - 10^2) = 17.32 mm above it; the edges are at 16.32 mm, z = 48.32 mm), so the tube
  # drops 1 mm onto them; its lower edges are 15.8 mm from the axis.
  support: {box: {min: [-0.010, -0.04, 0.04432], max: [0.010, 0.04, 0.04832]}, material: steel}
output: {timeseries_every: 0.0025, vtk_every: 0.01}
