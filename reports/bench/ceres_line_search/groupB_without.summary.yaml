# Calibration summary (SI units: Pa, rad; strains are fractions)
calibration: weng2013_groupB
target: weng2013_groupB
fidelity: calib
model: dem
ok: true
evaluations: 22
new_evaluations: 23
dem_runs: 115
wall_seconds: 63.122
chi2: 0.138901
dof: 4
jacobian_rank: 2
parameters:
  - {name: mu, path: materials.ball_ball.friction, value: 0.678458282, std_error: 0.0645266, identifiable: true, at_bound: false}
  - {name: bond_E_star, path: materials.ball_ball.bond.effective_modulus, value: 309445.565, std_error: 60272.8, identifiable: true, at_bound: false}
non_identifiable: []
envelope:
  phi: {fitted: 0.684475, target: 0.682424}
  c: {fitted: 109266, target: 114000}
tests:
  - sigma_3: 200000
    q_f: {fitted: 1.16595e+06, target: 1.1621e+06, uncertainty: 78000}
    eps_1_f: {fitted: 0.0867331, target: .nan, uncertainty: .nan}
    eps_v_end: {fitted: -0.099714, target: .nan, uncertainty: .nan}
    G: {fitted: .nan, target: 1.29e+08, uncertainty: 1.9e+07}
  - sigma_3: 400000
    q_f: {fitted: 1.85019e+06, target: 1.8452e+06, uncertainty: 112000}
    eps_1_f: {fitted: 0.0975045, target: .nan, uncertainty: .nan}
    eps_v_end: {fitted: -0.0959025, target: .nan, uncertainty: .nan}
    G: {fitted: .nan, target: 1.525e+08, uncertainty: 2.3e+07}
  - sigma_3: 800000
    q_f: {fitted: 3.17175e+06, target: 3.2113e+06, uncertainty: 181000}
    eps_1_f: {fitted: 0.0936324, target: 0.073, uncertainty: 0.02}
    eps_v_end: {fitted: -0.0724102, target: -0.04, uncertainty: 0.02}
    G: {fitted: .nan, target: 1.802e+08, uncertainty: 2.7e+07}
  - sigma_3: 1.3e+06
    q_f: {fitted: 4.8962e+06, target: 4.919e+06, uncertainty: 266000}
    eps_1_f: {fitted: 0.0805669, target: .nan, uncertainty: .nan}
    eps_v_end: {fitted: -0.0312021, target: .nan, uncertainty: .nan}
    G: {fitted: .nan, target: 2.026e+08, uncertainty: 3e+07}
  - sigma_3: 1.6e+06
    q_f: {fitted: 6.00444e+06, target: 5.9436e+06, uncertainty: 317000}
    eps_1_f: {fitted: 0.0886404, target: .nan, uncertainty: .nan}
    eps_v_end: {fitted: -0.0201485, target: .nan, uncertainty: .nan}
    G: {fitted: .nan, target: 2.13e+08, uncertainty: 3.2e+07}
residuals:
  q_f@200kPa: 0.0493494
  q_f@400kPa: 0.0445158
  q_f@0.8MPa: -0.218495
  eps_1_f@0.8MPa: 0.206324
  q_f@1.3MPa: -0.0856967
  q_f@1.6MPa: 0.191914
seed_spread:
  seeds: [1, 2]
  phi_sd: 0.00110871
  c_sd: 1478.85
stages:
  - {method: ceres, points: 21, objective: 0.138901}
