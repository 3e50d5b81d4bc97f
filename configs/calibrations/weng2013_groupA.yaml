# Group A (PI = 0) calibrated like group B (weng2013_groupB.yaml): mu and bond E* fitted to the
# group-A envelope (q_f at five pressures) and the strain at failure, Ceres LM from Table 1;
# the second seed gives the seed-to-seed spread of the fitted macro values.
name: weng2013_groupA
scene: scenes/weng2013_groupA.yaml
target: weng2013_groupA
model: dem
# calib, not ci, since session 21, as for group B: at ci mu ran to its upper bound 1.0.
fidelity: calib
seeds: [1, 2]
# As for group B, the truncated ci grading needs the paper's dense generation (mu_gen 0.01) to
# reach the measured friction angles; see configs/calibrations/ci.yaml.
fixed:
  specimen.generation_friction: "0.01"
parameters:
  - {path: materials.ball_ball.friction, name: mu, lower: 0.1, upper: 1.0, start: 0.5, scale: linear}
  - {path: materials.ball_ball.bond.effective_modulus, name: bond_E_star, lower: 0.05 MPa,
     upper: 5 MPa, start: 0.4 MPa, scale: log}
# G is reported beside its target, not fitted, for the reason given in weng2013_groupB.yaml.
weights: {q_f: 1, eps_1_f: 0.2, eps_v_end: 0, G: 0, phi: 0, c: 0}
optimizer:
  method: ceres
  global_stage: none
  fd_step: 0.05          # unit-cube units: well above the seed noise of q_f at ci fidelity
  max_iterations: 8
  function_tolerance: 1.0e-4
  parameter_tolerance: 1.0e-3
# calib was checked against standard for ball friction 0.3-0.7 only, and group A fits mu near
# 1, where calib was 4-6 % weak in q_f (reports/fidelity/levels/README.md, section 8): the fit
# is corrected at standard (session 25; about 1.5 min a step on two cores). Session 28 re-picked
# calib against `full`, which is 11-22 % stronger than standard at group B's Table 1 point
# (reports/fidelity/full_s28/): this refine now corrects towards a level known to be weak, and
# calib has not been checked against full at mu near 1. Kept until a full-scale set at group
# A's fit says which to trust.
refine:
  fidelity: standard
  iterations: 6
penalty: 1000
budget:
  evaluations: 120
  wall_time: 25 min   # the refine stage at standard takes most of it
