# The study's straw specimen (STUDY.md section 4, "our reading"): a hollow tube of bonded 1 mm
# corn-stover particles, outer diameter 60 mm, inner diameter 40 mm, length 50 mm, built as in
# the study's EDEM model: a factory fills the annulus around a solid core, the particles settle
# (a press gives the tube its length and a flat end), the bonds form at form_at, then the core
# is removed. About 10,900 particles; the results folder keeps the tube (final.csv, bonds.csv)
# for the straw experiments, which lay it on its support.
#
#   clod run examples/straw/tube.yaml --out results/straw_tube
#
# The study forms its bonds 1.92 s after generation; here the particles are at rest well before
# 0.5 s (see kinetic_energy in timeseries.csv), so the bonds form then. Change the tube with
#   --set specimens.0.tube={outer_diameter: 0.06, inner_diameter: 0.04, length: 0.05}
# and the particle radius with --set templates.straw.spheres.0.radius=0.001.
simulation: {duration: 0.6, time_step: {rayleigh_fraction: 0.2}, gravity: [0, 0, -9.81], seed: 1}
materials:
  straw: {density: 470, poisson: 0.4, shear_modulus: 1.7e6}
  steel: {density: 7850, poisson: 0.3, shear_modulus: 7.9e10}
interactions:
  # Straw-straw coefficients are not given: the straw-steel values, as parameters (STUDY.md 4).
  - pair: [straw, straw]
    restitution: 0.663
    friction: 0.226
    rolling_friction: 0.119
    bond:
      normal_stiffness: 9.361e7      # N/m^3
      shear_stiffness: 9.845e7       # N/m^3
      critical_normal_stress: 1.0e8  # Pa
      critical_shear_stress: 1.0e8   # Pa
      radius: 0.001                  # m, bond disk
      contact_radius: 0.001          # m, = the particle radius (the study's value)
      form_at: 0.5                   # s
  - {pair: [straw, steel], restitution: 0.663, friction: 0.226, rolling_friction: 0.119}
templates:
  straw: {material: straw, spheres: [{center: [0, 0, 0], radius: 0.001}]}
specimens:
  - name: tube
    tube: {outer_diameter: 0.060, inner_diameter: 0.040, length: 0.050}
    template: straw
    material: steel      # mould, core, floor and press
    base: [0, 0, 0]      # centre of the lower end; the axis points up (against gravity)
    packing: 0.55        # solid fraction: 10,313 particles
    press_speed: 0.25    # m/s: the press reaches z = 50 mm at 0.28 s
output: {timeseries_every: 0.01, vtk_every: 0.05}
