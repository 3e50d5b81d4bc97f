# Group B with the loop G fitted too (session 19, after the loops were slowed and ramped):
# particle E*, mu and bond E* against q_f at five pressures, the strain at failure and G at
# each pressure, at `fast` fidelity (its loop G is 17 % off `standard`'s, against ci's 39 %:
# reports/fidelity). One seed; Ceres LM from Table 1.
#   calibrate --target weng2013_groupB --config configs/calibrations/weng2013_groupB_fast_G.yaml
name: weng2013_groupB_fast_G
scene: scenes/weng2013_groupB.yaml
target: weng2013_groupB
model: dem
fidelity: fast
seeds: [1]
fixed:
  specimen.generation_friction: "0.01"
parameters:
  - {path: materials.ball_ball.friction, name: mu, lower: 0.1, upper: 1.0, start: 0.5, scale: linear}
  - {path: materials.ball_ball.bond.effective_modulus, name: bond_E_star, lower: 0.05 MPa,
     upper: 5 MPa, start: 0.35 MPa, scale: log}
  - {path: materials.ball_ball.effective_modulus, name: E_star, lower: 50 MPa, upper: 800 MPa,
     start: 200 MPa, scale: log}
weights: {q_f: 1, eps_1_f: 0.2, eps_v_end: 0, G: 1, phi: 0, c: 0}
optimizer:
  method: ceres
  global_stage: none
  fd_step: 0.05
  max_iterations: 8
  function_tolerance: 1.0e-4
  parameter_tolerance: 1.0e-3
penalty: 1000
budget:
  evaluations: 80
  wall_time: 25 min
