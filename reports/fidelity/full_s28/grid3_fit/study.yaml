# Session 28, third grid: calib (solid 0.8875, gap 3.5, walls 1.0) with walls at 1.1 of the
# scene's friction and/or porosity 0.285, at fit, seeds 113-144, against `full`.
name: grid3_fit_s28
scene: ../../../../configs/scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.8 MPa, 1.6 MPa]
cycles: false
seeds: [113, 114, 115, 116, 117, 118, 119, 120, 121, 122, 123, 124, 125, 126, 127, 128, 129, 130, 131, 132, 133, 134, 135, 136, 137, 138, 139, 140, 141, 142, 143, 144]
settings:
  - label: full
    reference: true
    level: full
    seeds: [1]
    set: {materials.ball_ball.friction: "0.678458", materials.ball_ball.bond.effective_modulus: "309.446 kPa", specimen.generation_friction: "0.01"}
  - label: base
    level: calib
    set: {materials.ball_ball.friction: "0.678458", materials.ball_ball.bond.effective_modulus: "309.446 kPa", specimen.generation_friction: "0.01"}
  - label: w1.1
    level: calib
    set: {materials.ball_ball.friction: "0.678458", materials.ball_ball.bond.effective_modulus: "309.446 kPa", specimen.generation_friction: "0.01", materials.ball_facet.friction: "0.33"}
  - label: n0.285
    level: calib
    set: {materials.ball_ball.friction: "0.678458", materials.ball_ball.bond.effective_modulus: "309.446 kPa", specimen.generation_friction: "0.01", specimen.porosity: "0.194366"}
  - label: n0.285_w1.1
    level: calib
    set: {materials.ball_ball.friction: "0.678458", materials.ball_ball.bond.effective_modulus: "309.446 kPa", specimen.generation_friction: "0.01", specimen.porosity: "0.194366", materials.ball_facet.friction: "0.33"}
