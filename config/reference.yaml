# The committed reference study (docs/reference-study.md): the paper's protocol as
# config/engine.yaml sets it (compression only from phi = 0.30 at the paper's rate 5e-4 per
# unit time, stages of 5e-3, adaptive relaxations and timestep), the four conditions at
# N = 1024 and 2048 (16 packings each) and at the paper's N = 16000 (8 each), and a
# reduced rolling-law sensitivity ensemble, run on this project's 2-core machine by
# scripts/reference_study.sh, committed under results/reference/ as they finish.  Then
#     ./study.sh --configfile config/reference.yaml
# redraws every figure and table from the committed packings (spectra are recomputed; no
# packing job runs for a complete size).
# Why the paper's own rate: phi_J rises with the rate with no plateau (3x already shifts
# it at N = 2048), the low-k C_ring_11 does not move detectably at any rate, and 3x would
# save only 30 % of the MD steps (docs/notes/rate-convergence.md).
# The N = 16000 packings run one at a time on both cores (scripts/reference_study.sh
# N16000-1, N16000-2 pass --config mpi_ranks=2): mpi_ranks is not a packing parameter, so
# the three sizes are one protocol and one finite-size series.
engine: {}                      # config/engine.yaml alone: the paper's schedule
conditions:
  - {name: frictional_A, mu: 1.0, model: A, protocol: standard}
  - {name: frictional_B, mu: 1.0, model: B, protocol: standard}
  - {name: frictionless, mu: 0.0, model: A, protocol: standard}
  - {name: switch, mu: 1.0, model: A, protocol: friction_switch}
  # the rolling-law sensitivity: frictional_A with LAMMPS's convention instead of
  # Eq. (rotation), seeds 1-8 (seed-paired with frictional_A) at N = 2048
  - {name: frictional_A_radius_weighted, mu: 1.0, model: A, protocol: standard, rolling: radius_weighted,
     sizes: [2048], samples: 8}
sizes: [1024, 2048, 16000]
samples: [16, 16, 8]           # 8 at the paper's N = 16000: ~30 min of both cores each
results: results/reference
analysis:
  n_max: 48                     # k up to 2 pi 48 / L ~ 8 at N = 2048 (L ~ 38), past the first peak;
                                # ~2.8 at N = 16000
  tolerance: 1.0e-12
  nu_shells: [1, 16]            # with nu_k_max: k in [2 pi/L, ~1] at every N, the paper's window at
  nu_k_max: 1.0                 # N = 16000 (shells 1-16, L ~ 106); shells 1-6 at N = 2048 (L ~ 38),
                                # 1-4 at 1024 (L ~ 27), from the estimated L, so every condition of
                                # one N shares its shells (set before any ensemble was seen)
  eta_window_fraction: [0.028, 0.236]  # the paper's R in [3, 25] at L ~ 106, as fractions of L
  radii: 16
  field_cutoff: 2.0
  resamples: 2000              # the expanded 95 % interval over 10 samples cuts its tails at 0.86 %:
                                # ~17 draws beyond each end (docs/verdicts.md)
