# clod calibrate: the EEPA plasticity ratio of the soil-soil contact for a bulk density kept after
# a confined compression to 1040 kg/m^3 and unloading (docs/experiments.md "compress"). The target
# 1028 kg/m^3 is the study's measured bulk density (STUDY.md section 3); the kept density lies
# below the pressed one by the springback (0.9 % at plasticity ratio 0.8, pressed to 896 kg/m^3),
# which the plasticity ratio sets. Not yet run to its end (each point takes minutes on 2 cores).
name: compress-plasticity
experiment: compress
set: {soil_model: eepa, press_density: 1040}
replicates: 1
method: bisection
targets:
  - {response: kept_bulk_density, value: 1028}
parameters:
  - {key: plasticity_ratio, min: 0.3, max: 0.95}
max_evaluations: 8
