# Session 28, second grid: calib at porosity 0.30 / 0.29 with wider bond gaps (and walls at
# the scene's friction) against the `full` reference at group B's Table 1 point.
name: calib_vs_full2_s28
scene: ../../../../configs/scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.8 MPa, 1.6 MPa]
cycles: false
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16]
settings:
  - label: full
    reference: true
    level: full
    seeds: [1, 2]
  - label: n0.30_g1.5_w0.8
    level: calib
    set: {specimen.porosity: "0.14634", materials.ball_ball.bond.gap: "1.0 mm"}
  - label: n0.30_g1.9_w0.8
    level: calib
    set: {specimen.porosity: "0.14634", materials.ball_ball.bond.gap: "1.2667 mm"}
  - label: n0.30_g2.3_w0.8
    level: calib
    set: {specimen.porosity: "0.14634", materials.ball_ball.bond.gap: "1.5333 mm"}
  - label: n0.29_g1.5_w0.8
    level: calib
    set: {specimen.porosity: "0.13415", materials.ball_ball.bond.gap: "1.0 mm"}
  - label: n0.29_g1.9_w0.8
    level: calib
    set: {specimen.porosity: "0.13415", materials.ball_ball.bond.gap: "1.2667 mm"}
  - label: n0.29_g2.3_w0.8
    level: calib
    set: {specimen.porosity: "0.13415", materials.ball_ball.bond.gap: "1.5333 mm"}
  - label: n0.30_g1.9_w1.0
    level: calib
    set: {specimen.porosity: "0.14634", materials.ball_ball.bond.gap: "1.2667 mm", materials.ball_facet.friction: "0.375"}
  - label: n0.29_g1.9_w1.0
    level: calib
    set: {specimen.porosity: "0.13415", materials.ball_ball.bond.gap: "1.2667 mm", materials.ball_facet.friction: "0.375"}
