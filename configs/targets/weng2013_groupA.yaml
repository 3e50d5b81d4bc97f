# Calibration target for group A (PI = 0) of the Toukoshan gravel, built from what the paper
# (reference/000, Weng et al. 2013 tests) reports; the raw laboratory curves are not published.
# measured: a number printed in the paper for the laboratory tests. reconstructed: derived from
# printed numbers (envelope -> q_f) or read from the paper's own PFC3D results; larger uncertainty.
name: weng2013_groupA
description: Toukoshan gravelly soil, group A (PI = 0), drained CTC, 305 x 610 mm
source: "Paper reference/000 (PFC3D study of Weng et al. 2013 large-scale triaxial tests)"
envelope:
  phi:
    value: 41.5 deg
    uncertainty: 1.0 deg
    kind: measured
    source: "Table 2, experimental friction angle, group A"
  c:
    value: 0.027 MPa
    uncertainty: 0.02 MPa
    kind: measured
    source: "Table 2, experimental cohesion, group A"
# q_f = sigma_1f - sigma_3 with sigma_1f = K_p sigma_3 + 2 c sqrt(K_p), K_p = (1+sin phi)/(1-sin phi),
# from phi 41.5 deg and c 0.027 MPa; uncertainty 5 % + 0.02 MPa.
# G: the paper's inset of Fig. 11 gives 227 MPa at the lowest and 394 MPa at the highest
# confining pressure of its simulations; between them G = 227 MPa (sigma_3 / 0.2 MPa)^0.265,
# the power law through the two end points (the paper calls the trend a square root of p,
# with p the mean stress of the loops); uncertainty 15 %.
tests:
  - sigma_3: 0.2 MPa
    q_f: {value: 0.9055 MPa, uncertainty: 0.065 MPa, kind: reconstructed,
          source: "Table 2 envelope (phi, c) at sigma_3 = 0.2 MPa"}
    G: {value: 227 MPa, uncertainty: 34 MPa, kind: reconstructed,
        source: "Fig. 11 inset, lowest confining pressure (paper's PFC3D)"}
  - sigma_3: 0.4 MPa
    q_f: {value: 1.6911 MPa, uncertainty: 0.105 MPa, kind: reconstructed,
          source: "Table 2 envelope (phi, c) at sigma_3 = 0.4 MPa"}
    G: {value: 272.8 MPa, uncertainty: 41 MPa, kind: reconstructed,
        source: "Fig. 11 inset, end-point power law"}
  - sigma_3: 0.8 MPa
    q_f: {value: 3.2623 MPa, uncertainty: 0.183 MPa, kind: reconstructed,
          source: "Table 2 envelope (phi, c) at sigma_3 = 0.8 MPa (paper's PFC3D: 3.2 MPa)"}
    eps_1_f: {value: 0.048, uncertainty: 0.02, kind: reconstructed,
              source: "Sect. 3.2, axial strain at failure of the PFC3D specimen, 4.8 %"}
    eps_v_end: {value: -0.10, uncertainty: 0.02, kind: reconstructed,
                source: "Sect. 3.2 / Fig. 8(a), final dilation of the PFC3D specimen about 10 %"}
    G: {value: 327.8 MPa, uncertainty: 49 MPa, kind: reconstructed,
        source: "Fig. 11 inset, end-point power law"}
  - sigma_3: 1.3 MPa
    q_f: {value: 5.2263 MPa, uncertainty: 0.281 MPa, kind: reconstructed,
          source: "Table 2 envelope (phi, c) at sigma_3 = 1.3 MPa"}
    G: {value: 372.9 MPa, uncertainty: 56 MPa, kind: reconstructed,
        source: "Fig. 11 inset, end-point power law"}
  - sigma_3: 1.6 MPa
    q_f: {value: 6.4047 MPa, uncertainty: 0.34 MPa, kind: reconstructed,
          source: "Table 2 envelope (phi, c) at sigma_3 = 1.6 MPa"}
    G: {value: 394 MPa, uncertainty: 59 MPa, kind: reconstructed,
        source: "Fig. 11 inset, highest confining pressure (paper's PFC3D)"}
