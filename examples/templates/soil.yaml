# The study's soil particles (../../../shared/STUDY.md section 3): black soil as 2-sphere "long" and
# 3-sphere clumps, radius 2 mm, scaled by a factor drawn from a normal distribution (mean 0.98,
# sd 0.379) truncated to [0.827, 1.25], mixed 50 % / 50 % by number (our reading). A factory on a
# virtual 295 x 45 mm rectangle at the top of the 300 x 50 x 100 mm open steel bin pours 0.55 kg
# at -2 m/s (STUDY.md section 5, soil bin preparation; the rate 1 kg/s is our choice).
# `clod check examples/templates/soil.yaml` prints the templates' mass properties.
simulation: {duration: 0.8, time_step: {rayleigh_fraction: 0.2}, gravity: [0, 0, -9.81], seed: 1}
materials:
  soil:  {density: 1300, poisson: 0.37, shear_modulus: 1.0e8}
  steel: {density: 7850, poisson: 0.30, youngs_modulus: 2.0e11}
interactions:
  - {pair: [soil, soil],  restitution: 0.336, friction: 0.212, rolling_friction: 0.417}
  - {pair: [soil, steel], restitution: 0.112, friction: 0.252, rolling_friction: 0.157}
templates:
  long2:                                     # 2 spheres, centre distance 1 mm
    material: soil
    spheres:
      - {center: [ 0.0005, 0, 0], radius: 0.002}
      - {center: [-0.0005, 0, 0], radius: 0.002}
  triple3:                                   # 3 spheres, the last two 0.82 mm apart
    material: soil
    spheres:
      - {center: [ 0.0,      0.0,     0], radius: 0.002}
      - {center: [-0.00071,  0.00041, 0], radius: 0.002}
      - {center: [-0.00071, -0.00041, 0], radius: 0.002}
geometries:
  bin: {box: {min: [0, 0, 0], max: [0.30, 0.05, 0.10], open_top: true}, material: steel}
  lid: {rectangle: {center: [0.15, 0.025, 0.095], size: [0.295, 0.045], normal: [0, 0, -1]}, virtual: true}
factories:
  - name: fill
    region: lid
    templates: {long2: 0.5, triple3: 0.5}
    total_mass: 0.55
    rate: 1.0                                # kg/s
    velocity: [0, 0, -2]
    size: {distribution: normal, mean: 0.98, std: 0.379, min: 0.827, max: 1.25}
output: {timeseries_every: 0.01, vtk_every: 0.0}
