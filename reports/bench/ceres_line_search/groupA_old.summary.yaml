# Calibration summary (SI units: Pa, rad; strains are fractions)
calibration: weng2013_groupA
target: weng2013_groupA
fidelity: calib
model: dem
ok: true
evaluations: 55
new_evaluations: 56
dem_runs: 280
wall_seconds: 151.732
chi2: 1.33474
dof: 4
jacobian_rank: 2
parameters:
  - {name: mu, path: materials.ball_ball.friction, value: 0.9999998142, std_error: 0.0387431, identifiable: true, at_bound: false}
  - {name: bond_E_star, path: materials.ball_ball.bond.effective_modulus, value: 125214.3476, std_error: 23039.7, identifiable: true, at_bound: false}
non_identifiable: []
envelope:
  phi: {fitted: 0.707495, target: 0.724312}
  c: {fitted: 46794.8, target: 27000}
tests:
  - sigma_3: 200000
    q_f: {fitted: 922749, target: 905500, uncertainty: 65000}
    eps_1_f: {fitted: 0.0419895, target: .nan, uncertainty: .nan}
    eps_v_end: {fitted: -0.0467718, target: .nan, uncertainty: .nan}
    G: {fitted: .nan, target: 2.27e+08, uncertainty: 3.4e+07}
  - sigma_3: 400000
    q_f: {fitted: 1.6931e+06, target: 1.6911e+06, uncertainty: 105000}
    eps_1_f: {fitted: 0.0593401, target: .nan, uncertainty: .nan}
    eps_v_end: {fitted: -0.06416, target: .nan, uncertainty: .nan}
    G: {fitted: .nan, target: 2.728e+08, uncertainty: 4.1e+07}
  - sigma_3: 800000
    q_f: {fitted: 3.18407e+06, target: 3.2623e+06, uncertainty: 183000}
    eps_1_f: {fitted: 0.0485869, target: 0.048, uncertainty: 0.02}
    eps_v_end: {fitted: -0.0372269, target: -0.1, uncertainty: 0.02}
    G: {fitted: .nan, target: 3.278e+08, uncertainty: 4.9e+07}
  - sigma_3: 1.3e+06
    q_f: {fitted: 5.0918e+06, target: 5.2263e+06, uncertainty: 281000}
    eps_1_f: {fitted: 0.0801529, target: .nan, uncertainty: .nan}
    eps_v_end: {fitted: -0.0713836, target: .nan, uncertainty: .nan}
    G: {fitted: .nan, target: 3.729e+08, uncertainty: 5.6e+07}
  - sigma_3: 1.6e+06
    q_f: {fitted: 6.09086e+06, target: 6.4047e+06, uncertainty: 340000}
    eps_1_f: {fitted: 0.0726194, target: .nan, uncertainty: .nan}
    eps_v_end: {fitted: -0.069616, target: .nan, uncertainty: .nan}
    G: {fitted: .nan, target: 3.94e+08, uncertainty: 5.9e+07}
residuals:
  q_f@200kPa: 0.265368
  q_f@400kPa: 0.0190339
  q_f@0.8MPa: -0.427504
  eps_1_f@0.8MPa: 0.00586883
  q_f@1.3MPa: -0.478664
  q_f@1.6MPa: -0.923061
seed_spread:
  seeds: [1, 2]
  phi_sd: 0.0125326
  c_sd: 10637.9
stages:
  - {method: ceres, points: 54, objective: 2.68376}
