# The DEM twin experiment (CTest `calibration_twin_dem`, label calibration): the target is made
# by `triaxial --emit-target` from the group-B scene with mu 0.5 and bond E* 0.35 MPa (and the
# dense generation below); the calibration starts 30 % away from both and must recover them
# within 5 %. Strength only (q_f at the five pressures), as in ci.yaml.
name: twin_ci
scene: scenes/weng2013_groupB.yaml
target: twin_groupB  # replaced by --target FILE in the test
model: dem
fidelity: ci
seeds: [1]
# The truncated ci grading packs looser than the paper's 11:1 grading: with the paper's
# medium-loose mu_gen 0.5 its envelope tops out near phi 34 deg even at mu 1.0 (measured),
# so the ci calibration generates dense (the paper's dense mu_gen, 0.01).
fixed:
  specimen.generation_friction: "0.01"
parameters:
  - {path: materials.ball_ball.friction, name: mu, lower: 0.1, upper: 1.0, start: 0.65, scale: linear}
  - {path: materials.ball_ball.bond.effective_modulus, name: bond_E_star, lower: 0.05 MPa,
     upper: 5 MPa, start: 0.455 MPa, scale: log}
weights: {q_f: 1, eps_1_f: 0, eps_v_end: 0, G: 0, curve: 0, phi: 0, c: 0}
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
