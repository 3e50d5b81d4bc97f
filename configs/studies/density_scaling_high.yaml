# Heavier quasi-static density scaling at standard (issue 7): factors 4 and 6 against the
# fidelity study's reference (standard, seeds 1-3, no scaling), beside
# configs/studies/density_scaling.yaml's factors 2 and 3. The reference is reused:
#
#   build/release/bin/fidelity_study --study configs/studies/density_scaling_high.yaml \
#       --out reports/fidelity/density_scaling_high --reference-csv REF_DIR/runs.csv
name: density_scaling_high
scene: ../scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.8 MPa, 1.6 MPa]
cycles: true
seeds: [1, 2, 3]
settings:
  - label: reference
    reference: true
    level: standard
  - label: density scaling 3
    level: standard
    set: {numerics.density_scaling: "3"}
  - label: density scaling 4
    level: standard
    set: {numerics.density_scaling: "4"}
  - label: density scaling 6
    level: standard
    set: {numerics.density_scaling: "6"}
