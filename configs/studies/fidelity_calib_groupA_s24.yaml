# The `calib` level at the point group A's calibration fits in session 24 (calib's walls at 0.8
# of the scene's friction): mu 0.988913, bond modulus 129.243 kPa, with the dense generation
# mu_gen 0.01 its calibration config fixes. Group A's scene; its own standard reference (4
# seeds) and calib with seeds 1-48 (reports/fidelity/levels/groupA_s24/). A point far outside
# the wall-friction grid's (ball friction 0.3-0.65).
#
#   build/release/bin/fidelity_study --study configs/studies/fidelity_calib_groupA_s24.yaml --out DIR
name: fidelity_calib_groupA_s24
scene: ../scenes/weng2013_groupA.yaml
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
    set: {materials.ball_ball.friction: "0.988913", materials.ball_ball.bond.effective_modulus: "129.243 kPa",
          specimen.generation_friction: "0.01"}
  - label: calib
    level: calib
    set: {materials.ball_ball.friction: "0.988913", materials.ball_ball.bond.effective_modulus: "129.243 kPa",
          specimen.generation_friction: "0.01"}
