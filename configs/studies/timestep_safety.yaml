# The timestep safety factor above the default 0.8 (issue 7): dt = safety * min sqrt(m / k_sum).
# Every setting steps on the same specimens (numerics.generation_timestep_safety 0.8, each
# seed's packing generated once), so the errors are the step's own, not a new packing's. The
# reference is the default 0.8 at standard with density scaling 3, the setting the full-scale
# test uses. With scaling the parser allows at most 1.1 (scene.hpp kMaxScaledTimestepSafety:
# at 1.2 the consolidation's unbalanced-force ratio stayed at about 1 %, at 1.5 no
# consolidation ended; without scaling the stability map allows 1.5).
# Strength only (no unload-reload loops): what the full-scale test is timed for.
#
#   build/release/bin/fidelity_study --study configs/studies/timestep_safety.yaml \
#       --out reports/fidelity/timestep_safety
name: timestep_safety
scene: ../scenes/weng2013_groupB.yaml
confining_pressures: [0.2 MPa, 0.8 MPa, 1.6 MPa]
cycles: false
seeds: [1, 2, 3]
settings:
  - label: safety 0.8 (reference)
    reference: true
    level: standard
    set: {numerics.density_scaling: "3", numerics.generation_timestep_safety: "0.8"}
  - label: safety 1.0
    level: standard
    set: {numerics.density_scaling: "3", numerics.timestep_safety: "1.0",
          numerics.generation_timestep_safety: "0.8"}
  - label: safety 1.1
    level: standard
    set: {numerics.density_scaling: "3", numerics.timestep_safety: "1.1",
          numerics.generation_timestep_safety: "0.8"}
