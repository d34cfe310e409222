# The worked example of docs/calibration.md: the soil-soil JKR surface energy that gives the
# study's funnel test (STUDY.md section 3: 200 mm top, 40 mm outlet 50 mm above the plate, 150 g)
# a heap of 35 degrees. Our soil flows out of this funnel only at low surface energies: about
# 14 degrees at 0 J/m^2, 44 at 0.05 J/m^2 (the heap grows up to the outlet and closes it), and
# from 0.2 J/m^2 up (the study's 0.74 included) it arches over the outlet. So the range is [0, 0.05].
# Five replicates per point: the search stops where the target lies inside the 95 % interval of
# the replicates' mean, and the packings differ by 1.5 to 3 degrees, so three (t = 4.30) give an
# interval of +-4 to 7 degrees that stops the search too early; three more packings confirm it.
name: repose-surface-energy
experiment: repose
replicates: 5
method: brent
targets:
  - {response: angle_of_repose, value: 35, tolerance: 1}
parameters:
  - {key: surface_energy, min: 0.0, max: 0.05}
max_evaluations: 8
confirmation_replicates: 3
