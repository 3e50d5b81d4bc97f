# Group B (PI = 22) of the paper: Table 1 micro-parameters, the five confining pressures.
name: weng2013_groupB
materials:
  density: 2150 kg/m3
  ball_ball:
    model: linear_pbond
    effective_modulus: 200 MPa
    kappa: 1.0
    friction: 0.5
    bond:
      effective_modulus: 0.35 MPa
      kappa: 1.0
      tensile_strength: 1.0 MPa
      cohesion: 1.0 MPa
      friction_angle: 0 deg      # not given in the paper; PFC's default
      radius_multiplier: 1.0
      gap: 0.5 mm
  ball_facet:
    effective_modulus: 350 MPa
    kappa: 1.0
    friction: 0.3
specimen:
  grading: toukoshan_gravel
  porosity: 0.20
  generation_friction: 0.5     # medium loose, the paper's best match
  fidelity: ci
  gravel_aspect_ratio: 1.0     # L/S of the gravel (Table 3); 1 keeps balls, above 1 equal-volume clumps
protocol:
  confining_pressures: [0.2 MPa, 0.4 MPa, 0.8 MPa, 1.3 MPa, 1.6 MPa]
  max_axial_strain: 0.15
  cycle_fractions: [0.30, 0.55]
numerics:
  local_damping: 0.7
  timestep_safety: 0.8
  seed: 1
