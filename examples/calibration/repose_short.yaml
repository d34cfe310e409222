# The worked example of docs/calibration.md: the soil-soil JKR surface energy that gives a funnel
# heap a target angle of repose. A shortened funnel (20 g; an 80 mm outlet and a 70 degree wall:
# over the study's 40 mm outlet our cohesive soil arches at 0.74 J/m^2) so that the whole plan runs
# in minutes; its small heaps have small angles (1.5 degrees without cohesion, 5.6 at 0.74 J/m^2),
# so the target is 3.5 degrees. For a laboratory angle use the full funnel (drop the `set:` keys).
# Three replicates per point: the search stops where the target lies inside the 95 % interval of
# the replicates' mean.
name: repose-surface-energy
experiment: repose
set: {mass: 0.02, funnel_top_diameter: 0.14, outlet_diameter: 0.08, funnel_angle: 70,
      fill_rate: 0.2, settle_time: 0.1, heap_time: 0.4}
replicates: 3
method: bisection
targets:
  - {response: angle_of_repose, value: 3.5, tolerance: 0.25}
parameters:
  - {key: surface_energy, min: 0.0, max: 0.74}
max_evaluations: 8
