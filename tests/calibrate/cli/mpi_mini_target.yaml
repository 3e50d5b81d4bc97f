# A two-pressure strength target for the MPI mini-calibration (mpi_mini.yaml): q_f of group B
# at 0.2 and 0.8 MPa, as in configs/targets/weng2013_groupB.yaml. Small so that the serial run
# and the mpirun run of the test each take seconds.
name: mpi_mini
description: group-B strength at two confining pressures (test input)
source: "configs/targets/weng2013_groupB.yaml (Table 2 envelope)"
tests:
  - sigma_3: 0.2 MPa
    q_f: {value: 1.1621 MPa, uncertainty: 0.078 MPa, kind: reconstructed,
          source: "Table 2 envelope (phi, c) at sigma_3 = 0.2 MPa"}
  - sigma_3: 0.8 MPa
    q_f: {value: 3.2113 MPa, uncertainty: 0.181 MPa, kind: reconstructed,
          source: "Table 2 envelope (phi, c) at sigma_3 = 0.8 MPa"}
