# The soil-steel restitution that makes a soil sphere dropped 100 mm on steel rebound to 9 mm
# (e = sqrt(0.009 / 0.1) = 0.3): a one-parameter search with Boost's TOMS 748 (docs/calibration.md).
name: drop-restitution
experiment: drop
set: {drop_height: 0.1}
method: brent
targets:
  - {response: rebound_height, value: 0.009, tolerance: 0.00009}
parameters:
  - {key: interactions.1.restitution, min: 0.05, max: 0.9}
max_evaluations: 12
