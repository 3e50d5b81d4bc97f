# Session 28, as it ran: the `calib` level of an uncommitted tree (solid-fraction scale 0.8875,
# bond-gap scale 3.5, walls at 1.0 of the scene's friction) against the `full` reference at
# group B's Table 1 point, seeds 65-112. At HEAD calib's factors differ (README.md section 3).
name: calib_vs_full_s28
scene: ../../../../configs/scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.8 MPa, 1.6 MPa]
cycles: false
seeds: [65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86,
        87, 88, 89, 90, 91, 92, 93, 94, 95, 96, 97, 98, 99, 100, 101, 102, 103, 104, 105, 106, 107, 108,
        109, 110, 111, 112]
settings:
  - label: full
    reference: true
    level: full
    seeds: [1, 2]
  - label: calib
    level: calib
  - label: ci
    level: ci
