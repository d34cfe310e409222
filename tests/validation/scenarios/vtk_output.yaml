# A few spheres dropped into an open box under a plane lid, with VTK output every 0.01 s
# (test_vtk.py).
simulation: {duration: 0.05, time_step: {rayleigh_fraction: 0.2}, gravity: [0, 0, -9.81], seed: 1}
materials:
  glass: {density: 2500, poisson: 0.25, youngs_modulus: 1.0e7}
interactions:
  - {pair: [glass, glass], restitution: 0.5, friction: 0.3, rolling_friction: 0.05}
templates:
  small: {material: glass, spheres: [{center: [0, 0, 0], radius: 0.004}]}
  large: {material: glass, spheres: [{center: [0, 0, 0], radius: 0.006}]}
particles:
  - {template: small, id: 10, position: [0.01, 0.01, 0.005], velocity: [0.2, 0, 0], angular_velocity: [0, 5, 0]}
  - {template: small, id: 3, position: [0.03, 0.01, 0.02], velocity: [0, 0.1, -0.5]}
  - {template: large, id: 5, position: [0.02, 0.03, 0.01], angular_velocity: [1, 2, 3]}
  - {template: large, position: [0.04, 0.04, 0.03], velocity: [-0.3, 0, 0]}
  - {template: small, position: [0.01, 0.04, 0.04]}
geometries:
  bin: {box: {min: [0, 0, 0], max: [0.05, 0.05, 0.1], open_top: true}, material: glass}
  lid: {plane: {point: [0.025, 0.025, 0.1], normal: [0, 0, -1]}, material: glass}
output: {timeseries_every: 0.005, vtk_every: 0.01}
