# The `calib` level (session 28: solid-fraction scale 0.89375, bond-gap scale 3.5, walls at 1.1
# of the scene's friction) against the `full` reference at group B's Table 1 point, on seeds
# 145-192, which chose nothing (the factors were picked on seeds 1-144). The reference is the two
# full-scale sets of reports/fidelity/full_s27/, strength only (stopped after the peak, no
# loops), so this study runs without loops too.
#
#   build/release/bin/fidelity_study --study configs/studies/calib_vs_full_s28.yaml --out DIR \
#       --reference-csv reports/fidelity/full_s28/reference_table1.csv
name: calib_vs_full_s28
scene: ../scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.8 MPa, 1.6 MPa]
cycles: false
seeds: [145, 146, 147, 148, 149, 150, 151, 152, 153, 154, 155, 156, 157, 158, 159, 160, 161,
        162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175, 176, 177, 178,
        179, 180, 181, 182, 183, 184, 185, 186, 187, 188, 189, 190, 191, 192]
settings:
  - label: full
    reference: true
    level: full
    seeds: [1, 2]
  - label: calib
    level: calib
  - label: ci
    level: ci
