# Base of test_bad_input_specimens.py: a valid straw tube (each variant spoils one thing).
simulation: {duration: 0.001, gravity: [0, 0, -9.81], seed: 1}
materials:
  straw: {density: 470, poisson: 0.4, shear_modulus: 1.7e6}
  steel: {density: 7850, poisson: 0.3, shear_modulus: 7.9e10}
interactions:
  - pair: [straw, straw]
    restitution: 0.663
    friction: 0.226
    bond: {normal_stiffness: 9.361e7, shear_stiffness: 9.845e7, critical_normal_stress: 1.0e8,
           critical_shear_stress: 1.0e8, radius: 0.001, contact_radius: 0.001, form_at: 0.5}
  - {pair: [straw, steel], restitution: 0.663, friction: 0.226}
templates:
  straw: {material: straw, spheres: [{center: [0, 0, 0], radius: 0.001}]}
  duo: {material: straw, spheres: [{center: [0, 0, 0], radius: 0.001}, {center: [0.001, 0, 0], radius: 0.001}]}
  steelball: {material: steel, spheres: [{center: [0, 0, 0], radius: 0.001}]}
geometries:
  lid: {plane: {point: [0, 0, 0.2], normal: [0, 0, -1]}, material: steel}
  pipe: {cylinder: {center: [0.2, 0, 0.05], axis: [0, 0, 1], radius: 0.01, length: 0.1}, material: steel}
specimens:
  - name: tube
    tube: {outer_diameter: 0.060, inner_diameter: 0.040, length: 0.010}
    template: straw
    material: steel
    packing: 0.58
    press_speed: 0.25
output: {timeseries_every: 0.001}
