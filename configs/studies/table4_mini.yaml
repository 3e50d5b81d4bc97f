# A two-run version of table4.yaml for CI (tests/experiments/cli/sensitivity_cli.cmake): one
# sweep of two friction values, one seed. With one seed the influence level is "n/a" (the rule
# needs the seed-to-seed spread); the test checks the runs, the log, resuming and the files.
name: table4_mini
scene: ../scenes/weng2013_groupB.yaml
fidelity: ci
sigma_3: 0.8 MPa
cycles: true
stop_after_peak: true
seeds: [1]
parallel: 2
sweeps:
  - name: friction
    label: Friction coefficient (mu)
    path: materials.ball_ball.friction
    values: ["0.5", "0.3"]
    figure: 17
    paper_beta: Medium
    paper_xi: Medium
