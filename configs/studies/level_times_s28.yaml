# The time of one calibration evaluation at the `calib` level re-picked in session 28, as
# level_times_s27.yaml measured the others: the main job's five pressures, strength only, no
# loops, every test stopped after its peak, seeds 1 and 2, each run on one engine thread, two
# at a time. The point is the main job's new fit (mu 0.502152, bond E* 252.783 kPa, mu_gen
# 0.01). The reference (standard) is not rerun: its times are in reports/bench/levels_s27/.
#
#   build/release/bin/fidelity_study --study configs/studies/level_times_s28.yaml --out DIR --skip-reference
name: level_times_s28
scene: ../scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.4 MPa, 0.8 MPa, 1.3 MPa, 1.6 MPa]
cycles: false
seeds: [1, 2]
settings:
  - label: standard
    reference: true
    level: standard
    set: {materials.ball_ball.friction: "0.502152", materials.ball_ball.bond.effective_modulus: "252.783 kPa",
          specimen.generation_friction: "0.01"}
  - label: calib
    level: calib
    set: {materials.ball_ball.friction: "0.502152", materials.ball_ball.bond.effective_modulus: "252.783 kPa",
          specimen.generation_friction: "0.01"}
  - label: calib_old_point
    level: calib
    set: {materials.ball_ball.friction: "0.678458", materials.ball_ball.bond.effective_modulus: "309.446 kPa",
          specimen.generation_friction: "0.01"}
