# The default calibration of `calibrate --target weng2013_groupB`: mu and bond E* fitted to
# the group-B envelope (q_f at five pressures) and strain at failure, Ceres LM from Table 1;
# the second seed gives the seed-to-seed spread of the fitted macro values.
name: weng2013_groupB
scene: scenes/weng2013_groupB.yaml
target: weng2013_groupB
model: dem
# calib, not ci, since session 21. Since session 28 calib is picked against the full-scale
# specimen: on new seeds its phi is within 0.46 deg and its c within 5.5 kPa of full's at Table 1
# and at session 27's fit, where ci's c is 57-64 kPa low (reports/fidelity/full_s28/). This run
# takes about 112 s (session 28: 29 evaluations, 102 s, then the rerun of the fitted point).
fidelity: calib
seeds: [1, 2]
# At ci fidelity the truncated grading needs the paper's dense generation (mu_gen 0.01) to
# reach the group-B friction angle (configs/calibrations/ci.yaml); calib keeps it, untested without.
fixed:
  specimen.generation_friction: "0.01"
parameters:
  - {path: materials.ball_ball.friction, name: mu, lower: 0.1, upper: 1.0, start: 0.5, scale: linear}
  - {path: materials.ball_ball.bond.effective_modulus, name: bond_E_star, lower: 0.05 MPa,
     upper: 5 MPa, start: 0.35 MPa, scale: log}
# The envelope (q_f at five pressures) and the strain at failure. G is not fitted at ci or
# calib fidelity: their loop G is about 40 and 33 % below standard's for the same parameters
# (fidelity studies, sessions 19 and 21), so a fit would raise E* to make up for the small specimen. (Before session 19
# the loops measured the speed reversal's transient, tenfold too stiff and scattered by tens of
# percent between seeds.) It is reported beside its target, not fitted. Measured
# alternatives within the 15-minute budget: E* and porosity free too with G weighted 1, Ceres
# stalled at objective 500; E* free with G and eps_1_f weighted 0.2, at 34. Free them at a
# higher fidelity (entries below).
#  - {path: materials.ball_ball.effective_modulus, name: E_star, lower: 50 MPa, upper: 800 MPa,
#     start: 200 MPa, scale: log}
#  - {path: specimen.porosity, name: porosity, lower: 0.15, upper: 0.30, start: 0.20}
weights: {q_f: 1, eps_1_f: 0.2, eps_v_end: 0, G: 0, phi: 0, c: 0}
optimizer:
  method: ceres
  global_stage: none
  fd_step: 0.05          # unit-cube units: well above the seed noise of q_f at ci fidelity (kept at calib)
  max_iterations: 8
  function_tolerance: 1.0e-4
  parameter_tolerance: 1.0e-3
penalty: 1000
budget:
  evaluations: 120
  wall_time: 12 min
