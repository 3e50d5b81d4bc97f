# Calibration summary (SI units: Pa, rad; strains are fractions)
calibration: weng2013_groupA
target: weng2013_groupA
fidelity: calib
model: dem
ok: true
evaluations: 25
new_evaluations: 26
dem_runs: 130
wall_seconds: 74.338
chi2: 1.29162
dof: 4
jacobian_rank: 2
parameters:
  - {name: mu, path: materials.ball_ball.friction, value: 0.9889129483, std_error: 0.0329788, identifiable: true, at_bound: false}
  - {name: bond_E_star, path: materials.ball_ball.bond.effective_modulus, value: 129242.9751, std_error: 22115.4, identifiable: true, at_bound: false}
non_identifiable: []
envelope:
  phi: {fitted: 0.71441, target: 0.724312}
  c: {fitted: 29742.6, target: 27000}
tests:
  - sigma_3: 200000
    q_f: {fitted: 903900, target: 905500, uncertainty: 65000}
    eps_1_f: {fitted: 0.0397921, target: .nan, uncertainty: .nan}
    eps_v_end: {fitted: -0.044259, target: .nan, uncertainty: .nan}
    G: {fitted: .nan, target: 2.27e+08, uncertainty: 3.4e+07}
  - sigma_3: 400000
    q_f: {fitted: 1.6687e+06, target: 1.6911e+06, uncertainty: 105000}
    eps_1_f: {fitted: 0.0656887, target: .nan, uncertainty: .nan}
    eps_v_end: {fitted: -0.0739092, target: .nan, uncertainty: .nan}
    G: {fitted: .nan, target: 2.728e+08, uncertainty: 4.1e+07}
  - sigma_3: 800000
    q_f: {fitted: 3.14251e+06, target: 3.2623e+06, uncertainty: 183000}
    eps_1_f: {fitted: 0.0707155, target: 0.048, uncertainty: 0.02}
    eps_v_end: {fitted: -0.0709317, target: -0.1, uncertainty: 0.02}
    G: {fitted: .nan, target: 3.278e+08, uncertainty: 4.9e+07}
  - sigma_3: 1.3e+06
    q_f: {fitted: 5.00757e+06, target: 5.2263e+06, uncertainty: 281000}
    eps_1_f: {fitted: 0.0629074, target: .nan, uncertainty: .nan}
    eps_v_end: {fitted: -0.0693198, target: .nan, uncertainty: .nan}
    G: {fitted: .nan, target: 3.729e+08, uncertainty: 5.6e+07}
  - sigma_3: 1.6e+06
    q_f: {fitted: 6.26889e+06, target: 6.4047e+06, uncertainty: 340000}
    eps_1_f: {fitted: 0.0749766, target: .nan, uncertainty: .nan}
    eps_v_end: {fitted: -0.0559108, target: .nan, uncertainty: .nan}
    G: {fitted: .nan, target: 3.94e+08, uncertainty: 5.9e+07}
residuals:
  q_f@200kPa: -0.0246105
  q_f@400kPa: -0.213327
  q_f@0.8MPa: -0.654575
  eps_1_f@0.8MPa: 0.227155
  q_f@1.3MPa: -0.778386
  q_f@1.6MPa: -0.399441
seed_spread:
  seeds: [1, 2]
  phi_sd: 0.00819516
  c_sd: 2707.78
stages:
  - {method: ceres, points: 24, objective: 1.29162}
