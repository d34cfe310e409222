# Three soil-soil parameters fitted to two figures of the shortened funnel at once by the
# response-surface procedure: Plackett-Burman screening, steepest ascent, Box-Behnken, quadratic
# fits, NLopt, a confirmation run (docs/calibration.md). About 30 runs of some 15 s each; not run
# on the development machine: a corner of the screening design that arches (held_mass) stops it.
# The targets stand for your measurements. One target alone does not give a unique set.
name: soil-response-surface
experiment: repose
set: {mass: 0.02, funnel_top_diameter: 0.14, outlet_diameter: 0.08, funnel_angle: 70,
      fill_rate: 0.2, settle_time: 0.1, heap_time: 0.4}
method: response-surface
targets:
  - {response: angle_of_repose, value: 4, tolerance: 0.5}
  - {response: heap_height, value: 0.015, tolerance: 0.001}
parameters:
  - {key: surface_energy, min: 0.0, max: 0.74}
  - {key: interactions.0.friction, min: 0.1, max: 0.5}
  - {key: interactions.0.rolling_friction, min: 0.05, max: 0.5}
