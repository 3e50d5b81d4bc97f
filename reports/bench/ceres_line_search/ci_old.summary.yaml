# Calibration summary (SI units: Pa, rad; strains are fractions)
calibration: ci
target: weng2013_groupB
fidelity: ci
model: dem
ok: true
evaluations: 36
new_evaluations: 36
dem_runs: 180
wall_seconds: 51.6959
chi2: 0.267311
dof: 3
jacobian_rank: 2
parameters:
  - {name: mu, path: materials.ball_ball.friction, value: 0.5487181328, std_error: 0.0627318, identifiable: true, at_bound: false}
  - {name: bond_E_star, path: materials.ball_ball.bond.effective_modulus, value: 355714.3613, std_error: 68719.7, identifiable: true, at_bound: false}
non_identifiable: []
envelope:
  phi: {fitted: 0.681974, target: 0.682424}
  c: {fitted: 113029, target: 114000}
tests:
  - sigma_3: 200000
    q_f: {fitted: 1.16166e+06, target: 1.1621e+06, uncertainty: 78000}
    eps_1_f: {fitted: 0.0783221, target: .nan, uncertainty: .nan}
    eps_v_end: {fitted: -0.0995204, target: .nan, uncertainty: .nan}
    G: {fitted: .nan, target: 1.29e+08, uncertainty: 1.9e+07}
  - sigma_3: 400000
    q_f: {fitted: 1.87785e+06, target: 1.8452e+06, uncertainty: 112000}
    eps_1_f: {fitted: 0.0694446, target: .nan, uncertainty: .nan}
    eps_v_end: {fitted: -0.0551467, target: .nan, uncertainty: .nan}
    G: {fitted: .nan, target: 1.525e+08, uncertainty: 2.3e+07}
  - sigma_3: 800000
    q_f: {fitted: 3.15882e+06, target: 3.2113e+06, uncertainty: 181000}
    eps_1_f: {fitted: 0.0760843, target: 0.073, uncertainty: 0.02}
    eps_v_end: {fitted: -0.0542571, target: -0.04, uncertainty: 0.02}
    G: {fitted: .nan, target: 1.802e+08, uncertainty: 2.7e+07}
  - sigma_3: 1.3e+06
    q_f: {fitted: 4.84648e+06, target: 4.919e+06, uncertainty: 266000}
    eps_1_f: {fitted: 0.0837005, target: .nan, uncertainty: .nan}
    eps_v_end: {fitted: -0.0331994, target: .nan, uncertainty: .nan}
    G: {fitted: .nan, target: 2.026e+08, uncertainty: 3e+07}
  - sigma_3: 1.6e+06
    q_f: {fitted: 5.99264e+06, target: 5.9436e+06, uncertainty: 317000}
    eps_1_f: {fitted: 0.0914288, target: .nan, uncertainty: .nan}
    eps_v_end: {fitted: -0.0188917, target: .nan, uncertainty: .nan}
    G: {fitted: .nan, target: 2.13e+08, uncertainty: 3.2e+07}
residuals:
  q_f@200kPa: -0.00568112
  q_f@400kPa: 0.291475
  q_f@0.8MPa: -0.289948
  q_f@1.3MPa: -0.272623
  q_f@1.6MPa: 0.154688
seed_spread:
  seeds: [1]
  phi_sd: .nan
  c_sd: .nan
stages:
  - {method: ceres, points: 35, objective: 0.373774}
