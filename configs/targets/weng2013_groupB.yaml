# Calibration target for group B (PI = 22) of the Toukoshan gravel, built from what the paper
# (reference/000, Weng et al. 2013 tests) reports; the raw laboratory curves are not published.
# measured: a number printed in the paper for the laboratory tests. reconstructed: derived from
# printed numbers (envelope -> q_f) or read from the paper's own PFC3D results; larger uncertainty.
name: weng2013_groupB
description: Toukoshan gravelly soil, group B (PI = 22), drained CTC, 305 x 610 mm
source: "Paper reference/000 (PFC3D study of Weng et al. 2013 large-scale triaxial tests)"
envelope:
  phi:
    value: 39.1 deg
    uncertainty: 1.0 deg
    kind: measured
    source: "Table 2, experimental friction angle, group B"
  c:
    value: 0.114 MPa
    uncertainty: 0.02 MPa
    kind: measured
    source: "Table 2, experimental cohesion, group B"
# q_f = sigma_1f - sigma_3 with sigma_1f = K_p sigma_3 + 2 c sqrt(K_p), K_p = (1+sin phi)/(1-sin phi),
# from phi 39.1 deg and c 0.114 MPa; uncertainty 5 % + 0.02 MPa.
# G: the paper's inset of Fig. 11 gives 129 MPa at the lowest and 213 MPa at the highest
# confining pressure of its simulations; between them G = 129 MPa (sigma_3 / 0.2 MPa)^0.241,
# the power law through the two end points (the paper calls the trend a square root of p,
# with p the mean stress of the loops); uncertainty 15 %.
tests:
  - sigma_3: 0.2 MPa
    q_f: {value: 1.1621 MPa, uncertainty: 0.078 MPa, kind: reconstructed,
          source: "Table 2 envelope (phi, c) at sigma_3 = 0.2 MPa"}
    G: {value: 129 MPa, uncertainty: 19 MPa, kind: reconstructed,
        source: "Fig. 11 inset, lowest confining pressure (paper's PFC3D)"}
  - sigma_3: 0.4 MPa
    q_f: {value: 1.8452 MPa, uncertainty: 0.112 MPa, kind: reconstructed,
          source: "Table 2 envelope (phi, c) at sigma_3 = 0.4 MPa"}
    G: {value: 152.5 MPa, uncertainty: 23 MPa, kind: reconstructed,
        source: "Fig. 11 inset, end-point power law"}
  - sigma_3: 0.8 MPa
    q_f: {value: 3.2113 MPa, uncertainty: 0.181 MPa, kind: reconstructed,
          source: "Table 2 envelope (phi, c) at sigma_3 = 0.8 MPa (paper's PFC3D: 3.04 MPa)"}
    eps_1_f: {value: 0.073, uncertainty: 0.02, kind: reconstructed,
              source: "Sect. 3.2, axial strain at failure of the PFC3D specimen, 7.3 %"}
    eps_v_end: {value: -0.04, uncertainty: 0.02, kind: reconstructed,
                source: "Sect. 3.2 / Fig. 8(b), final dilation of the PFC3D specimen about 4 %"}
    G: {value: 180.2 MPa, uncertainty: 27 MPa, kind: reconstructed,
        source: "Fig. 11 inset, end-point power law"}
  - sigma_3: 1.3 MPa
    q_f: {value: 4.919 MPa, uncertainty: 0.266 MPa, kind: reconstructed,
          source: "Table 2 envelope (phi, c) at sigma_3 = 1.3 MPa"}
    G: {value: 202.6 MPa, uncertainty: 30 MPa, kind: reconstructed,
        source: "Fig. 11 inset, end-point power law"}
  - sigma_3: 1.6 MPa
    q_f: {value: 5.9436 MPa, uncertainty: 0.317 MPa, kind: reconstructed,
          source: "Table 2 envelope (phi, c) at sigma_3 = 1.6 MPa"}
    G: {value: 213 MPa, uncertainty: 32 MPa, kind: reconstructed,
        source: "Fig. 11 inset, highest confining pressure (paper's PFC3D)"}
