# Tiny study for the test suite: the whole DAG in a few minutes on 2 cores.
# Packings of 64 disks with a fast schedule (not the paper's physics: too small to fit
# exponents meaningfully, but every rule, file and figure is made).
engine:
  initial_packing_fraction: 0.45
  strain_rate: 0.05             # [1/time] 100x the paper's
  stage_strain: 0.01
  global_damping: 5.0
  max_relaxation_time: 10.0
  relaxed_force_tolerance: 1.0e-3
conditions:
  - {name: frictional_A, mu: 1.0, model: A, protocol: standard}
  - {name: frictional_B, mu: 1.0, model: B, protocol: standard}
  - {name: frictionless, mu: 0.0, model: A, protocol: standard}
  - {name: switch, mu: 1.0, model: A, protocol: friction_switch}
  # a test of a protocol choice (a condition with engine values of its own): the paper's
  # schedule read literally, packings taken as relaxed, through every rule that reads them
  - {name: test_literal_schedule, mu: 1.0, model: A, protocol: standard, samples: 2,
     about: "the paper's schedule read literally", engine: {relaxation: fixed, relaxation_time: 5.0, spin_drag: false, final_state: as_relaxed}}
sizes: [64]
samples: 3
analysis:
  n_max: 8
  nu_shells: [1, 4]
  eta_window_fraction: [0.14, 0.25]
  radii: 6
  field_cutoff: 1.0
  resamples: 100
