name: fidelity_dense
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
  - label: x100 porosity 0.19
    level: x100
    set: {specimen.porosity: "0.19"}
  - label: x100 porosity 0.18
    level: x100
    set: {specimen.porosity: "0.18"}
  - label: x100 porosity 0.19 gap 0.75
    level: x100
    set: {specimen.porosity: "0.19", materials.ball_ball.bond.gap: "0.75 mm"}
  - label: fast porosity 0.19
    level: fast
    set: {specimen.porosity: "0.19"}
