# A diagnostic of the `calib` level's miss at the mu 0.3 point (fidelity_calib_mu03.yaml:
# calib's q_f 3.5 % and 4.3 % above standard's at 0.8 and 1.6 MPa). The same point with
# frictionless walls (platens and cylinder; the scene's ball_facet friction is 0.3): if the
# small specimen's excess strength is end restraint, it should shrink here. Its own standard
# reference (4 seeds) and calib with 48 seeds; not a level choice.
#
#   build/release/bin/fidelity_study --study configs/studies/fidelity_calib_mu03_smooth.yaml --out DIR
name: fidelity_calib_mu03_smooth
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
    set: {materials.ball_ball.friction: "0.3", materials.ball_ball.bond.effective_modulus: "1 MPa",
          materials.ball_facet.friction: "0"}
  - label: calib
    level: calib
    set: {materials.ball_ball.friction: "0.3", materials.ball_ball.bond.effective_modulus: "1 MPa",
          materials.ball_facet.friction: "0"}
