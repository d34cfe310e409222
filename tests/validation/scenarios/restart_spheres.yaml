# test_restart.py: spheres of two sizes poured by a factory into a box while a mesh paddle sweeps
# through them (spheres, factories mid-pour, a moving and rotating mesh).
simulation: {duration: 0.12, time_step: {rayleigh_fraction: 0.2}, gravity: [0, 0, -9.81], seed: 5}
materials:
  soil: {density: 1300, poisson: 0.37, shear_modulus: 4.0e6}
  steel: {density: 7800, poisson: 0.3, youngs_modulus: 2.0e8}
interactions:
  - {pair: [soil, soil], restitution: 0.4, friction: 0.4, rolling_friction: 0.1}
  - {pair: [soil, steel], restitution: 0.5, friction: 0.3, rolling_friction: 0.05}
templates:
  small: {material: soil, spheres: [{center: [0, 0, 0], radius: 0.003}]}
  large: {material: soil, spheres: [{center: [0, 0, 0], radius: 0.0045}]}
geometries:
  bin: {box: {min: [0, 0, 0], max: [0.08, 0.05, 0.2], open_top: true}, material: steel}
  fill: {box: {min: [0.005, 0.005, 0.05], max: [0.075, 0.045, 0.12]}, virtual: true}
  paddle:
    rectangle: {center: [0.01, 0.025, 0.02], size: [0.04, 0.03], normal: [1, 0, 0]}
    as_mesh: true
    material: steel
    motion:
      - {translate: {velocity: [0.3, 0, 0]}, start: 0.02, end: 0.1}
      - {rotate: {axis: [0, 1, 0], center: [0.01, 0.025, 0.02], angular_velocity: 2.0}}
factories:
  - name: pour
    region: fill
    templates: {small: 0.5, large: 0.5}
    count: 400
    count_rate: 8000
    velocity: [0, 0, -0.5]
    max_attempts: 100
output: {timeseries_every: 0.003}
