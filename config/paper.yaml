# The paper's scale (Sec. II, IV): N = 16000 disks (L ~ 106), mu = 1 models A and B,
# mu = 0, and the friction-switch protocol, with the paper's compression schedule
# (1e5 steps at 5e-8 per step, 5e5 relaxation steps, fixed).  Meant for a cluster:
#     ./study.sh --configfile config/paper.yaml --profile profiles/slurm
# One packing is ~1e8 MD steps (1e12 atom-steps, ~1.5 days on one core at the measured
# 8e6 atom-steps/s): set mpi_ranks for several ranks per packing.
engine:
  timestep: 1.0e-4
  initial_packing_fraction: 0.30
  compression_rate: 5.0e-8
  compression_steps: 100000
  relaxation_steps: 500000
  relaxation: fixed
  final_force_tolerance: 1.0e-8   # balance to ~2e-9; 1e-9 costs 4x at N = 128 (README, Benchmarks)
  max_cycles: 2000
conditions:
  - {name: frictional_A, mu: 1.0, model: A, protocol: standard}
  - {name: frictional_B, mu: 1.0, model: B, protocol: standard}
  - {name: frictionless, mu: 0.0, model: A, protocol: standard}
  - {name: switch, mu: 1.0, model: A, protocol: friction_switch}
sizes: [16000]
samples: 50
mpi_ranks: 16
analysis:
  n_max: 128
  tolerance: 1.0e-12
  nu_window: [0.06, 1.0]
  eta_window: [3.0, 25.0]
  radii: 20
  field_cutoff: 2.0
  resamples: 1000
