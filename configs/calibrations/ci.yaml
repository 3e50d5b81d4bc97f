# The CI check (CTest label `calibration`): strength only (q_f at the five pressures, no
# cycles, each test stopped after its peak) at ci fidelity, mu and bond E* free, started more
# than 3 deg and 30 kPa away from the group-B envelope. Pass: phi within 1 deg, c within 0.02 MPa.
name: ci
scene: scenes/weng2013_groupB.yaml
target: weng2013_groupB
model: dem
fidelity: ci
seeds: [1]
# The truncated ci grading packs looser than the paper's 11:1 grading: with the paper's
# medium-loose mu_gen 0.5 its envelope tops out near phi 34 deg even at mu 1.0 (measured),
# so the ci calibration generates dense (the paper's dense mu_gen, 0.01).
fixed:
  specimen.generation_friction: "0.01"
parameters:
  - {path: materials.ball_ball.friction, name: mu, lower: 0.1, upper: 1.0, start: 0.3, scale: linear}
  - {path: materials.ball_ball.bond.effective_modulus, name: bond_E_star, lower: 0.05 MPa,
     upper: 5 MPa, start: 0.2 MPa, scale: log}
weights: {q_f: 1, eps_1_f: 0, eps_v_end: 0, G: 0, phi: 0, c: 0}
optimizer:
  method: ceres
  fd_step: 0.05
  max_iterations: 10
  function_tolerance: 1.0e-4
  parameter_tolerance: 1.0e-3
penalty: 1000
budget:
  evaluations: 60
  wall_time: 9 min
