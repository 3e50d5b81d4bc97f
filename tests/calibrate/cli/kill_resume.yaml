# The kill-and-resume test's calibration (tests/calibrate/cli/kill_resume.sh): the analytic
# fake model with a 40 ms delay per parameter set standing in for a DEM run, so that a seeded
# SIGKILL lands inside the optimizer, between and during log writes. Ceres with its batched
# Jacobians, then the uncertainty Jacobian and a second seed, as a DEM calibration does.
name: kill_resume
scene: scenes/weng2013_groupB.yaml
target: weng2013_groupB
model: fake
fake_noise: 0.002
fake_delay: 40 ms
fidelity: ci
seeds: [1, 2]
parameters:
  - {path: materials.ball_ball.friction, name: mu, lower: 0.1, upper: 1.0, start: 0.3}
  - {path: materials.ball_ball.bond.effective_modulus, name: bond_E_star, lower: 0.05 MPa,
     upper: 5 MPa, start: 0.2 MPa, scale: log}
  - {path: specimen.porosity, name: n, lower: 0.12, upper: 0.3, start: 0.25}
weights: {q_f: 1, eps_1_f: 1, eps_v_end: 0, G: 0, phi: 0, c: 0}
optimizer:
  method: ceres
  fd_step: 0.05
  max_iterations: 10
penalty: 1000
budget:
  evaluations: 60
  wall_time: 10 min
