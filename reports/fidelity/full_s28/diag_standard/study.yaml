# Session 28: what makes `full` stronger than `standard` at group B's Table 1 point?
# standard's density (porosity 0.0909 in the scene gives 0.20 at standard's solid-fraction
# scale 0.88) and its bond gap relative to the matrix ball (full's 0.5 mm at 4.7 mm balls is
# 0.851 mm at standard's 8 mm).
name: diag_standard_s28
scene: ../../../../configs/scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.8 MPa, 1.6 MPa]
cycles: false
seeds: [1]
settings:
  - label: base
    reference: true
    level: standard
  - label: porosity020
    level: standard
    set: {specimen.porosity: "0.0909"}
  - label: gap0851
    level: standard
    set: {materials.ball_ball.bond.gap: "0.851 mm"}
  - label: both
    level: standard
    set: {specimen.porosity: "0.0909", materials.ball_ball.bond.gap: "0.851 mm"}
