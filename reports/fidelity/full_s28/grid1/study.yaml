# Session 28: calib's solid fraction and bond gap against the `full` reference at group B's
# Table 1 point (two full seeds, reports/fidelity/full_s28/reference_table1.csv). calib's
# porosity is 1 - 0.82 (1 - scene porosity); its gap 1.5 x the scene's.
name: calib_vs_full_s28
scene: ../../../../configs/scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.8 MPa, 1.6 MPa]
cycles: false
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
settings:
  - label: full
    reference: true
    level: full
    seeds: [1, 2]
  - label: n0.344_g0.75
    level: calib
  - label: n0.344_g1.064
    level: calib
    set: {materials.ball_ball.bond.gap: "0.709 mm"}
  - label: n0.300_g0.75
    level: calib
    set: {specimen.porosity: "0.14634"}
  - label: n0.300_g1.064
    level: calib
    set: {specimen.porosity: "0.14634", materials.ball_ball.bond.gap: "0.709 mm"}
  - label: n0.270_g0.75
    level: calib
    set: {specimen.porosity: "0.10976"}
  - label: n0.270_g1.064
    level: calib
    set: {specimen.porosity: "0.10976", materials.ball_ball.bond.gap: "0.709 mm"}
  - label: n0.250_g0.75
    level: calib
    set: {specimen.porosity: "0.08537"}
  - label: n0.250_g1.064
    level: calib
    set: {specimen.porosity: "0.08537", materials.ball_ball.bond.gap: "0.709 mm"}
  - label: n0.230_g0.75
    level: calib
    set: {specimen.porosity: "0.06098"}
  - label: n0.230_g1.064
    level: calib
    set: {specimen.porosity: "0.06098", materials.ball_ball.bond.gap: "0.709 mm"}
