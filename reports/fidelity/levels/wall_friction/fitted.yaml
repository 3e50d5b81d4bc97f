# Session 24: calib with the walls' friction (platens and cylinder, materials.ball_facet,
# 0.3 in the scene) scaled by 0.5 and 0.75, on the seeds that chose calib (1-48), against the
# reference runs of an earlier study (--reference-csv). See README.md here.
# They ran with git 34e5e15, where calib did not scale the walls; at later commits calib
# multiplies these values by its 0.8 (0.12 and 0.18 installed).
name: wall_friction_fitted
scene: ../../../../configs/scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.8 MPa, 1.6 MPa]
cycles: true
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24,
        25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46,
        47, 48]
settings:
  - label: reference
    reference: true
    level: standard
    seeds: [1, 2, 3, 4]
    set: {materials.ball_ball.friction: "0.65", materials.ball_ball.bond.effective_modulus: "317 kPa", specimen.generation_friction: "0.01"}
  - label: calib_w050
    level: calib
    set: {materials.ball_ball.friction: "0.65", materials.ball_ball.bond.effective_modulus: "317 kPa", specimen.generation_friction: "0.01", materials.ball_facet.friction: "0.15"}
  - label: calib_w075
    level: calib
    set: {materials.ball_ball.friction: "0.65", materials.ball_ball.bond.effective_modulus: "317 kPa", specimen.generation_friction: "0.01", materials.ball_facet.friction: "0.225"}
