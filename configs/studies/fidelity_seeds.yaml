# The default fidelity's phi and c error, resolved: the fidelity study (fidelity.yaml) gives
# each ci setting 6 seeds, and ci's seed-to-seed sd of c (about 16 kPa) leaves its mean
# uncertain by about 7 kPa, as much as the 10 kPa goal itself. Here the ci default and the two
# neighbours closest to the goal get 48 seeds each (their means to about 2.5 kPa), and the
# reference 6 (about 2 kPa), and two denser ci specimens. Same scene, pressures and loops as
# fidelity.yaml.
#
#   build/release/bin/fidelity_study --study configs/studies/fidelity_seeds.yaml --out DIR \
#       [--only-reference | --reference-csv REF_DIR/runs.csv]
name: fidelity_seeds
scene: ../scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.8 MPa, 1.6 MPa]
cycles: true
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24,
        25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46,
        47, 48]
settings:
  - label: reference
    reference: true
    level: standard
    seeds: [1, 2, 3, 4, 5, 6]
  - label: default
    level: ci
  - label: safety 0.6
    level: ci
    set: {numerics.timestep_safety: "0.6"}
  - label: damping 0.85
    level: ci
    set: {numerics.local_damping: "0.85"}
  # A denser ci specimen (the scene's porosity 0.20 is 0.36 at ci, 0.19 is 0.352, 0.18 is
  # 0.344): does the density take the c error away?
  - label: porosity 0.19
    level: ci
    set: {specimen.porosity: "0.19"}
  - label: porosity 0.18
    level: ci
    set: {specimen.porosity: "0.18"}
