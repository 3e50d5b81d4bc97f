# The paper's one-at-a-time study (Weng et al., §4, Table 4, Figs. 15-19): sweeps at
# sigma_3 = 0.8 MPa around group B, each run with unload-reload cycles so beta and xi against
# eta_f come out of the macro analysis (G from the run's own loops). Values are written as in
# the base scene, so the base point (n 0.20, E* 200 MPa, mu 0.5, bond E* 0.35 MPa, AR 1.0) is
# one run per seed, shared by every sweep.
# Run: sensitivity --study configs/studies/table4.yaml --out reports/table4
name: table4
scene: ../scenes/weng2013_groupB.yaml
fidelity: ci
sigma_3: 0.8 MPa
cycles: true
stop_after_peak: true      # beta and xi are defined up to the peak (eta_f <= 1)
seeds: [1, 2, 3]
parallel: 2
influence_rule:
  eta_lo: 0.3
  eta_hi: 0.95
  medium: 2.0
  high: 4.0
sweeps:
  - name: porosity
    label: Porosity (n)
    path: specimen.porosity
    values: ["0.10", "0.15", "0.20", "0.25", "0.30"]
    figure: 15
    paper_beta: Low
    paper_xi: High
  - name: particle_modulus
    label: Particle effective modulus (E*)
    path: materials.ball_ball.effective_modulus
    # The paper does not list its E* values; 0.5x to 2x group B's 200 MPa.
    values: [100 MPa, 150 MPa, 200 MPa, 300 MPa, 400 MPa]
    figure: 16
    paper_beta: Low
    paper_xi: High
  - name: friction
    label: Friction coefficient (mu)
    path: materials.ball_ball.friction
    values: ["0.2", "0.3", "0.5", "0.6", "0.8"]
    figure: 17
    paper_beta: Medium
    paper_xi: Medium
  - name: bond_modulus
    label: Bond effective modulus (bond E*)
    path: materials.ball_ball.bond.effective_modulus
    values: [0.15 MPa, 0.35 MPa, 0.5 MPa, 0.65 MPa, 0.8 MPa]
    figure: 18
    paper_beta: Medium
    paper_xi: Low
  - name: aspect_ratio
    label: Gravel aspect ratio (AR)
    path: specimen.gravel_aspect_ratio
    values: ["1.0", "1.2", "2.0"]
    figure: 19
    paper_beta: High
    paper_xi: Low
