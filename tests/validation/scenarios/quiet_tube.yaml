# test_quiet_stop.py: the small bonded straw tube of restart_tube.yaml, made, bonded and dropped
# onto a plane; test_quiet_stop.py gives it the quiet stop (simulation.stop_when_quiet).
simulation: {duration: 0.6, time_step: {rayleigh_fraction: 0.2}, gravity: [0, 0, -9.81], seed: 1}
materials:
  straw: {density: 470, poisson: 0.4, shear_modulus: 1.7e6}
  steel: {density: 7850, poisson: 0.3, shear_modulus: 7.9e10}
interactions:
  - pair: [straw, straw]
    restitution: 0.663
    friction: 0.226
    bond: {normal_stiffness: 9.361e7, shear_stiffness: 9.845e7, critical_normal_stress: 2.0e5,
           critical_shear_stress: 2.0e5, radius: 0.001, contact_radius: 0.0011, form_at: 0.07}
  - {pair: [straw, steel], restitution: 0.663, friction: 0.226}
templates:
  straw: {material: straw, spheres: [{center: [0, 0, 0], radius: 0.001}]}
geometries:
  floor: {plane: {point: [0, 0, -0.002], normal: [0, 0, 1]}, material: steel}
specimens:
  - name: tube
    tube: {outer_diameter: 0.024, inner_diameter: 0.012, length: 0.006}
    template: straw
    material: steel
    packing: 0.55
    press_speed: 0.5
output: {timeseries_every: 0.001}
