# The MPI mini-calibration (CTest calibration_mpi_np2): ci fidelity, mu free, strength at two
# pressures, a budget of 3 evaluations (the start and one Ceres Jacobian), then the
# uncertainty Jacobian and a second seed for the spread, so about 10 DEM runs on two
# specimens. Run serially and under `mpirun -np 2`; the logs must be identical.
name: mpi_mini
scene: scenes/weng2013_groupB.yaml
target: mpi_mini  # replaced by --target FILE in the test
model: dem
fidelity: ci
seeds: [1, 2]
fixed:
  specimen.generation_friction: "0.01"
parameters:
  - {path: materials.ball_ball.friction, name: mu, lower: 0.1, upper: 1.0, start: 0.6, scale: linear}
weights: {q_f: 1, eps_1_f: 0, eps_v_end: 0, G: 0, curve: 0, phi: 0, c: 0}
optimizer:
  method: ceres
  fd_step: 0.05
  max_iterations: 2
penalty: 1000
budget:
  evaluations: 3
  wall_time: 9 min
