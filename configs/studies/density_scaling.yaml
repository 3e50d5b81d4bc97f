# Quasi-static density scaling (numerics.density_scaling, issue 7): the step grows by the
# factor and the balls whose own critical step was shorter get the inertial mass it needs.
# Its error against the fidelity study's reference (standard, seeds 1-3), at standard, where
# the grading spans 8-33 mm, and at ci (10-16 mm, where scaling reaches every ball):
#
#   build/release/bin/fidelity_study --study configs/studies/density_scaling.yaml \
#       --out reports/fidelity/density_scaling --reference-csv REF_DIR/runs.csv
name: density_scaling
scene: ../scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.8 MPa, 1.6 MPa]
cycles: true
seeds: [1, 2, 3]
settings:
  - label: reference
    reference: true
    level: standard
  - label: density scaling 2
    level: standard
    set: {numerics.density_scaling: "2"}
  - label: density scaling 3
    level: standard
    set: {numerics.density_scaling: "3"}
  - label: default
    level: ci
    seeds: [1, 2, 3, 4, 5, 6]
  - label: density scaling 1.5
    level: ci
    seeds: [1, 2, 3, 4, 5, 6]
    set: {numerics.density_scaling: "1.5"}
