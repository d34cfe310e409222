# The EEPA half of issue 29 item 4: the plain disk and No. 1 at 1000x, soil cutting and soil
# seeding at 5 km/h, 3 replicates (12 cases), on the study's bed pressed to the paper's
# 1028 kg/m^3 with the elasto-plastic soil (docs/experiments.md "The soil model").
# Each full-size EEPA bed takes hours (the EEPA step is 5e-7 s); beds and cases resume from
# their checkpoints when the sweep is run again into the same folder.
#   clod sweep examples/study/eepa.yaml --dry-run
#   clod sweep examples/study/eepa.yaml --out DIR --jobs 2 --threads 1
name: eepa
replicates: 3
speeds: [5]
set:
  soil_model: eepa
designs:
  - profile: original
  - profile: no1
    magnification: 1000
experiments:
  - name: soil-cutting
  - name: soil-seeding
