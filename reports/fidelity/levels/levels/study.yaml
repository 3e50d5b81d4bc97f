name: fidelity_levels
scene: ../../../../configs/scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.8 MPa, 1.6 MPa]
cycles: true
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24,
        25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46,
        47, 48]
settings:
  - label: reference
    reference: true
    level: standard
    seeds: [1, 2, 3, 4, 5, 6]
  - label: x90
    level: x90
  - label: x100
    level: x100
  - label: x100 I 3e-3
    level: x100
    set: {protocol.inertial_number: "3e-3"}
  - label: x100c16
    level: x100c16
  - label: fast
    level: fast
