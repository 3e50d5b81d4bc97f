# Session 25: which of group A's differences makes calib 1.18 deg weak there? Group A's fitted
# point (mu 0.988913, bond modulus 129.243 kPa, mu_gen 0.01) on group B's scene, whose only
# other differences from group A's are the particle modulus (200 MPa, not 400) and the bond
# modulus Table 1 gives (replaced here). Its own standard reference (4 seeds) and calib with
# seeds 1-48 (reports/fidelity/levels/groupAparams_onB_s25/).
#
#   build/release/bin/fidelity_study --study configs/studies/fidelity_calib_groupAparams_onB_s25.yaml --out DIR
name: fidelity_calib_groupAparams_onB_s25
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
    set: {materials.ball_ball.friction: "0.988913", materials.ball_ball.bond.effective_modulus: "129.243 kPa",
          specimen.generation_friction: "0.01"}
  - label: calib
    level: calib
    set: {materials.ball_ball.friction: "0.988913", materials.ball_ball.bond.effective_modulus: "129.243 kPa",
          specimen.generation_friction: "0.01"}
