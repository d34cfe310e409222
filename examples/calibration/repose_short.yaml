# A quick form of the worked example of docs/calibration.md (repose_surface_energy.yaml): the
# soil-soil JKR surface energy that gives a funnel heap a target angle of repose. A shortened
# funnel (20 g; an 80 mm outlet, a 70 degree wall) so that the whole plan runs in minutes; its
# small heaps are mostly one layer of particles on the steel with a low mound (1.6 degrees
# without cohesion, 4.0 at 0.74 J/m^2), so the target is 3 degrees: a check of the loop, not
# an angle to compare with a laboratory heap (use the full funnel, repose_surface_energy.yaml).
# Three replicates per point: the search stops where the target lies inside the 95 % interval of
# the replicates' mean; three more packings then confirm it.
name: repose-short
experiment: repose
set: {mass: 0.02, funnel_top_diameter: 0.14, outlet_diameter: 0.08, funnel_angle: 70,
      fill_rate: 0.2, settle_time: 0.1, heap_time: 0.4}
replicates: 3
method: bisection
targets:
  - {response: angle_of_repose, value: 3.0, tolerance: 0.2}
parameters:
  - {key: surface_energy, min: 0.0, max: 0.74}
max_evaluations: 8
