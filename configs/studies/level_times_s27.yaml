# The time of one CTC test and of one calibration evaluation at each reduced level and at
# standard, in one run (issue 7's "Must show"). The main job's evaluation as it runs: its five
# pressures, strength only, no unload-reload loops, every test stopped after its peak, at the
# point it fits (mu 0.678458, bond modulus 309.446 kPa, mu_gen 0.01). Two seeds per level; each
# run on one engine thread, two runs at a time (reports/bench/levels.md, session 27).
#
#   build/release/bin/fidelity_study --study configs/studies/level_times_s27.yaml --out DIR
name: level_times_s27
scene: ../scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.4 MPa, 0.8 MPa, 1.3 MPa, 1.6 MPa]
cycles: false
seeds: [1, 2]
settings:
  - label: standard
    reference: true
    level: standard
    set: {materials.ball_ball.friction: "0.678458", materials.ball_ball.bond.effective_modulus: "309.446 kPa",
          specimen.generation_friction: "0.01"}
  - label: ci
    level: ci
    set: {materials.ball_ball.friction: "0.678458", materials.ball_ball.bond.effective_modulus: "309.446 kPa",
          specimen.generation_friction: "0.01"}
  - label: calib
    level: calib
    set: {materials.ball_ball.friction: "0.678458", materials.ball_ball.bond.effective_modulus: "309.446 kPa",
          specimen.generation_friction: "0.01"}
  - label: fast
    level: fast
    set: {materials.ball_ball.friction: "0.678458", materials.ball_ball.bond.effective_modulus: "309.446 kPa",
          specimen.generation_friction: "0.01"}
