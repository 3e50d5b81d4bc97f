# The fidelity study of issue 7 (bench/fidelity_study): the wall time of a CTC triaxial set
# (three pressures, stopped after the peak, with the two unload-reload loops for G) against
# its error in q_f, phi, c and G relative to the reference, one point per setting, over seeds.
# Each setting is a fidelity level plus scene values changed by YAML path (`set:`); a setting
# without `seeds:` uses the study's. Group B (parallel bond) is the scene of the calibration.
#
#   build/release/bin/fidelity_study --study configs/studies/fidelity.yaml --out DIR \
#       [--only-reference | --reference-csv REF_DIR/runs.csv]
name: fidelity
scene: ../scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.8 MPa, 1.6 MPa]
cycles: true
seeds: [1, 2, 3, 4, 5, 6]
settings:
  - label: reference
    reference: true
    level: standard
    seeds: [1, 2, 3]
  - label: default
    level: ci
  - label: safety 0.4
    level: ci
    set: {numerics.timestep_safety: "0.4"}
  - label: safety 0.5
    level: ci
    set: {numerics.timestep_safety: "0.5"}
  - label: safety 0.6
    level: ci
    set: {numerics.timestep_safety: "0.6"}
  # The scene parser allows safety up to 1 (the stability map calls up to 1.5 stable).
  - label: safety 1.0
    level: ci
    set: {numerics.timestep_safety: "1.0"}
  # ci's inertial-number limit is 2.5e-3: half and double of it.
  - label: I 1.25e-3
    level: ci
    set: {protocol.inertial_number: "1.25e-3"}
  - label: I 5e-3
    level: ci
    set: {protocol.inertial_number: "5e-3"}
  - label: damping 0.5
    level: ci
    set: {numerics.local_damping: "0.5"}
  - label: damping 0.85
    level: ci
    set: {numerics.local_damping: "0.85"}
  # The loops' platen speed (default 0.1 of the shearing speed): at the shearing speed (the
  # ramp of protocol.cycle_ramp_strain still on), and half the default for convergence.
  - label: loops at 1
    level: ci
    set: {protocol.cycle_speed_fraction: "1"}
  - label: loops at 0.05
    level: ci
    set: {protocol.cycle_speed_fraction: "0.05"}
  - label: default
    level: fast
    seeds: [1, 2, 3]
