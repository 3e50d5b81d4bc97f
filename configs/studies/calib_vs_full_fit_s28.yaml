# The `calib` level (session 28; configs/studies/calib_vs_full_s28.yaml) against a `full` reference away from the point its factors
# were picked at: session 27's main-job fit (ball friction 0.678458, bond E* 309.446 kPa, the
# dense generation mu_gen 0.01). The reference is one full-scale set, strength only (seed 1,
# reports/fidelity/full_s28/reference_fit.csv; at Table 1 two full seeds agreed within 0.02
# deg and 0.6 kPa). Seeds 145-192, no loops.
#
#   build/release/bin/fidelity_study --study configs/studies/calib_vs_full_fit_s28.yaml \
#       --out DIR --reference-csv reports/fidelity/full_s28/reference_fit.csv
name: calib_vs_full_fit_s28
scene: ../scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.8 MPa, 1.6 MPa]
cycles: false
seeds: [145, 146, 147, 148, 149, 150, 151, 152, 153, 154, 155, 156, 157, 158, 159, 160, 161,
        162, 163, 164, 165, 166, 167, 168, 169, 170, 171, 172, 173, 174, 175, 176, 177, 178,
        179, 180, 181, 182, 183, 184, 185, 186, 187, 188, 189, 190, 191, 192]
settings:
  - label: full
    reference: true
    level: full
    seeds: [1]
    set: {materials.ball_ball.friction: "0.678458", materials.ball_ball.bond.effective_modulus: "309.446 kPa",
          specimen.generation_friction: "0.01"}
  - label: calib
    level: calib
    set: {materials.ball_ball.friction: "0.678458", materials.ball_ball.bond.effective_modulus: "309.446 kPa",
          specimen.generation_friction: "0.01"}
  - label: ci
    level: ci
    set: {materials.ball_ball.friction: "0.678458", materials.ball_ball.bond.effective_modulus: "309.446 kPa",
          specimen.generation_friction: "0.01"}
