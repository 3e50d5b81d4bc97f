# Its committed page ran before session 24, when calib did not scale the walls' friction;
# rerun now, calib's rows run with the walls at 0.8 of the friction (reports/fidelity/levels/wall_friction/).
# The `calib` level at a second point of the parameter space, which it was not fitted at:
# group B with the ball friction 0.3 instead of 0.5 and the bond modulus 1 MPa instead of
# 0.35 (the two parameters the group-B calibration moves). Its own standard reference (4
# seeds), calib and ci with 48 seeds each.
#
#   build/release/bin/fidelity_study --study configs/studies/fidelity_calib_mu03.yaml --out DIR
name: fidelity_calib_mu03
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
    seeds: [1, 2, 3, 4]
    set: {materials.ball_ball.friction: "0.3", materials.ball_ball.bond.effective_modulus: "1 MPa"}
  - label: calib
    level: calib
    set: {materials.ball_ball.friction: "0.3", materials.ball_ball.bond.effective_modulus: "1 MPa"}
  - label: default
    level: ci
    set: {materials.ball_ball.friction: "0.3", materials.ball_ball.bond.effective_modulus: "1 MPa"}
