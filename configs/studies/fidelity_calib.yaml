# Its committed page ran before session 24, when calib did not scale the walls' friction;
# rerun now, calib's rows run with the walls at 0.8 of the friction (reports/fidelity/levels/wall_friction/).
# The `calib` level (session 21) against the standard reference, on seeds it was not chosen
# on. The level was chosen from reports/fidelity/levels/ (seeds 1-48, group B); here it runs
# seeds 49-96 of group B beside the ci default, the reference being the 6-seed standard runs
# of reports/fidelity/seeds/reference/. Same scene, pressures and loops as fidelity.yaml.
#
#   build/release/bin/fidelity_study --study configs/studies/fidelity_calib.yaml --out DIR \
#       --reference-csv reports/fidelity/seeds/reference/runs.csv
name: fidelity_calib
scene: ../scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.8 MPa, 1.6 MPa]
cycles: true
seeds: [49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69,
        70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91,
        92, 93, 94, 95, 96]
settings:
  - label: reference
    reference: true
    level: standard
    seeds: [1, 2, 3, 4, 5, 6]
  - label: calib
    level: calib
  - label: default
    level: ci
