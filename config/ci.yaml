# Tiny study for the test suite: the whole DAG in a few minutes on 2 cores.
# Packings of 64 disks with a fast schedule (not the paper's physics: too small to fit
# exponents meaningfully, but every rule, file and figure is made).
engine:
  timestep: 1.0e-4
  initial_packing_fraction: 0.45
  compression_rate: 5.0e-6
  compression_steps: 2000
  check_interval: 1000
  rest_speed: 1.0e-3
  global_damping: 5.0
  max_relaxation_steps: 100000
  relaxed_force_tolerance: 1.0e-3
  final_force_tolerance: 1.0e-8
  max_final_relaxation_steps: 1000000
conditions:
  - {name: frictional_A, mu: 1.0, model: A, protocol: standard}
  - {name: frictional_B, mu: 1.0, model: B, protocol: standard}
  - {name: frictionless, mu: 0.0, model: A, protocol: standard}
  - {name: switch, mu: 1.0, model: A, protocol: friction_switch}
sizes: [64]
samples: 3
analysis:
  n_max: 8
  nu_window: [0.5, 5.0]
  eta_window: [1.0, 1.8]
  radii: 6
  field_cutoff: 1.0
  resamples: 100
