# One sphere against a flat triangle mesh (test_mesh_impact.py): the twin of wall_impact.yaml with
# the floor as a 0.4 m square of 4 x 4 cells (32 triangles). The test moves the landing point onto
# a face, an edge and a vertex with --set.
simulation: {duration: 1.0e-3, time_step: 5.0e-7, gravity: [0, 0, 0], seed: 1}
materials:
  glass: {density: 2500, poisson: 0.25, youngs_modulus: 1.0e9}
interactions:
  - {pair: [glass, glass], restitution: 0.5, friction: 0.0, rolling_friction: 0.0, rolling_model: none}
templates:
  ball: {material: glass, spheres: [{center: [0, 0, 0], radius: 0.01}]}
particles:
  - {template: ball, id: 1, position: [0.03, 0.07, 0.01001], velocity: [0, 0, -1.0]}
geometries:
  floor: {rectangle: {center: [0, 0, 0], size: [0.4, 0.4], normal: [0, 0, 1], divisions: [4, 4]},
          as_mesh: true, material: glass}
output: {timeseries_every: 1.0e-5}
