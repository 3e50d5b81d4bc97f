# The default calibration of `calibrate --target weng2013_groupB`: the four micro-parameters
# the paper varies (particle E*, mu, bond E*, porosity) fitted to the group-B target (q_f at
# five pressures, strain at failure and dilation at 0.8 MPa, G(p)), Ceres LM from Table 1.
name: weng2013_groupB
scene: scenes/weng2013_groupB.yaml
target: weng2013_groupB
model: dem
fidelity: ci
seeds: [1, 2]
# At ci fidelity the truncated grading needs the paper's dense generation (mu_gen 0.01) to
# reach the group-B friction angle; see configs/calibrations/ci.yaml.
fixed:
  specimen.generation_friction: "0.01"
parameters:
  - {path: materials.ball_ball.friction, name: mu, lower: 0.1, upper: 1.0, start: 0.5, scale: linear}
  - {path: materials.ball_ball.effective_modulus, name: E_star, lower: 50 MPa, upper: 800 MPa,
     start: 200 MPa, scale: log}
  - {path: materials.ball_ball.bond.effective_modulus, name: bond_E_star, lower: 0.05 MPa,
     upper: 5 MPa, start: 0.35 MPa, scale: log}
  - {path: specimen.porosity, name: porosity, lower: 0.15, upper: 0.30, start: 0.20, scale: linear}
weights: {q_f: 1, eps_1_f: 0.5, eps_v_end: 0.5, G: 1, phi: 0, c: 0}
optimizer:
  method: ceres
  global_stage: none
  fd_step: 0.05          # unit-cube units: well above the seed noise of q_f at ci fidelity
  max_iterations: 15
  function_tolerance: 1.0e-4
  parameter_tolerance: 1.0e-3
penalty: 1000
budget:
  evaluations: 120
  wall_time: 15 min
