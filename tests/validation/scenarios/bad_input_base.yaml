# A valid scenario that test_bad_input.py spoils one key at a time (each variant is written to the
# test's work folder). Keep one key per line: the test finds the line it expects in the messages.
simulation:
  duration: 1.0e-3
  time_step: 1.0e-5
  gravity: [0, 0, -9.81]
materials:
  glass:
    density: 2500
    poisson: 0.25
    youngs_modulus: 1.0e7
interactions:
  - {pair: [glass, glass], restitution: 0.5, friction: 0.3, rolling_friction: 0.05}
templates:
  ball:
    material: glass
    spheres: [{center: [0, 0, 0], radius: 0.01}]
particles:
  - {template: ball, id: 1, position: [0, 0, 0.02]}
  - {template: ball, id: 2, position: [0.05, 0, 0.02]}
geometries:
  floor: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}, material: glass}
output: {timeseries_every: 1.0e-4}
