# Beyond the paper: Morris elementary effects over the Table 4 parameters (same ranges as the
# sweeps of table4.yaml), on phi and c (Mohr-Coulomb over three confining pressures), G, q_f
# and beta / xi at eta_f = 0.9 from the 0.8 MPa test. 4 trajectories x 6 points x 3 pressures
# = 72 DEM runs at ci fidelity.
# Run: sensitivity --study configs/studies/morris.yaml --out reports/table4/morris
name: morris
scene: ../scenes/weng2013_groupB.yaml
fidelity: ci
sigma_3: 0.8 MPa
cycles: true
stop_after_peak: true
seeds: [1]
parallel: 2
morris:
  trajectories: 4
  levels: 4
  seed: 1
  confining_pressures: [0.4 MPa, 0.8 MPa, 1.3 MPa]
  flow_pressure: 0.8 MPa
  flow_eta: 0.9
  factors:
    - {name: porosity, path: specimen.porosity, low: "0.10", high: "0.30"}
    - {name: particle_modulus, path: materials.ball_ball.effective_modulus, low: 100 MPa, high: 400 MPa}
    - {name: friction, path: materials.ball_ball.friction, low: "0.2", high: "0.8"}
    - {name: bond_modulus, path: materials.ball_ball.bond.effective_modulus, low: 0.15 MPa, high: 0.8 MPa}
    - {name: aspect_ratio, path: specimen.gravel_aspect_ratio, low: "1.0", high: "2.0"}
