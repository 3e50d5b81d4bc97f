# Session 24: calib as the level now stands (wall_friction_scale 0.8, chosen from the grid of
# table1/fitted/mu03.yaml on seeds 1-48) on seeds 49-96, which chose nothing, against the
# reference runs of an earlier study (--reference-csv). See README.md here.
name: wall_friction_confirm_table1
scene: ../../../../configs/scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.8 MPa, 1.6 MPa]
cycles: true
seeds: [49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65, 66, 67, 68, 69,
        70, 71, 72, 73, 74, 75, 76, 77, 78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 91,
        92, 93, 94, 95, 96]
settings:
  - label: reference
    reference: true
    level: standard
    seeds: [1, 2, 3, 4, 5, 6]
  - label: calib
    level: calib
