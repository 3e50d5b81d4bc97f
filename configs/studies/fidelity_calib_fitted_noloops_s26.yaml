# The main job's evaluation as it runs: strength only, no unload-reload loops (G is not
# weighted), every test stopped after its peak, at the point it fits (mu 0.678458, bond
# modulus 309.446 kPa, mu_gen 0.01). Its own standard reference without loops (4 seeds) and
# calib with seeds 1-48 (reports/fidelity/levels/fitted_noloops_s26/, session 26): the speed-up
# and the errors of the calibration's own evaluation.
#
#   build/release/bin/fidelity_study --study configs/studies/fidelity_calib_fitted_noloops_s26.yaml --out DIR
name: fidelity_calib_fitted_noloops_s26
scene: ../scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.8 MPa, 1.6 MPa]
cycles: false
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24,
        25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46,
        47, 48]
settings:
  - label: reference
    reference: true
    level: standard
    seeds: [1, 2, 3, 4]
    set: {materials.ball_ball.friction: "0.678458", materials.ball_ball.bond.effective_modulus: "309.446 kPa",
          specimen.generation_friction: "0.01"}
  - label: calib
    level: calib
    set: {materials.ball_ball.friction: "0.678458", materials.ball_ball.bond.effective_modulus: "309.446 kPa",
          specimen.generation_friction: "0.01"}
