# The default, embedded study: every figure and table on a 2-core laptop in about
# 15-20 minutes (measured: see README).  Small systems (N = 128 and 256 disks, 10
# samples per condition) with a fast compression schedule: 0.01 strain per cycle at
# 5e-6 per MD step instead of the paper's 5e-3 at 5e-8, and adaptive relaxations.
# For the paper's scale use config/paper.yaml on a cluster.
engine:
  timestep: 1.0e-4              # [time] ~50 steps per Hertz collision at the target pressure
  initial_packing_fraction: 0.45
  compression_rate: 5.0e-6      # per MD step (paper: 5e-8), for the time budget
  compression_steps: 2000       # [steps] per compression stage (paper: 1e5)
  check_interval: 1000
  rest_speed: 1.0e-3            # [length/time] dilute gas "at rest" (relaxation ends)
  global_damping: 5.0           # [mass/time]
  max_relaxation_steps: 100000
  relaxed_force_tolerance: 1.0e-3
  final_force_tolerance: 1.0e-8
  max_final_relaxation_steps: 1000000
conditions:
  - {name: frictional_A, mu: 1.0, model: A, protocol: standard}
  - {name: frictional_B, mu: 1.0, model: B, protocol: standard}
  - {name: frictionless, mu: 0.0, model: A, protocol: standard}
  - {name: switch, mu: 1.0, model: A, protocol: friction_switch}
sizes: [128, 256]
samples: 10
analysis:
  n_max: 16
  nu_window: [0.4, 2.5]         # [1/length] lowest shells of the N = 256 cells (L ~ 14)
  eta_window: [1.0, 3.5]        # [length] up to L/4
  radii: 12
  field_cutoff: 1.5
  resamples: 1000
