# The committed reference study (issue 11): the four conditions at N = 1024 and 2048,
# 16 packings each (and a reduced rolling-law sensitivity ensemble, below), with the
# paper's protocol as config/engine.yaml sets it (compression only from the dilute
# phi = 0.30 at the paper's rate 5e-4 per unit time, stages of 5e-3, adaptive relaxations
# and timestep), run on this project's 2-core machine
# (scripts/reference_study.sh) and its packings, ensembles, structure files, tables and
# figures committed under results/reference/ as they complete.  Once they are,
#     ./study.sh --configfile config/reference.yaml
# redraws every figure and table from the committed packings (spectra are recomputed; no
# packing job runs).
# Why the paper's own rate, not a faster one: when this run started, the rate benchmark
# (results/benchmarks/rate.csv, N = 1024) had 30x and 100x making denser frictional
# packings (phi_J +0.02), and too few seeds at 3x and 10x to call them indistinguishable.
# Complete since (8 seeds per point, README "Rate convergence"): phi_J rises with the rate
# with no plateau (3x already distinguishable at N = 2048), the low-k C_ring_11 does not
# move detectably at any rate, and 3x would save only 30 % of the MD steps, so the
# paper's rate stays.  Measured cost of this run
# (results/reference/summary/packings.csv): 12.3 h of one core for the 136 packings, the
# wall time per packing 2.7-3.2x that of N = 1024, so N = 4096 would need 22-27 h more:
# 2048 is the largest N of the issue's ~12 h budget.
engine: {}                      # config/engine.yaml alone: the paper's schedule
conditions:
  - {name: frictional_A, mu: 1.0, model: A, protocol: standard}
  - {name: frictional_B, mu: 1.0, model: B, protocol: standard}
  - {name: frictionless, mu: 0.0, model: A, protocol: standard}
  - {name: switch, mu: 1.0, model: A, protocol: friction_switch}
  # the rolling-law sensitivity (issue 11): frictional_A with LAMMPS's convention instead of
  # Eq. (rotation), seeds 1-8 (seed-paired with frictional_A) at the largest N only; the
  # issue's N = 4096 is beyond this run's budget (N = 2048 is its largest size)
  - {name: frictional_A_radius_weighted, mu: 1.0, model: A, protocol: standard, rolling: radius_weighted,
     sizes: [2048], samples: 8}
sizes: [1024, 2048, 16000]
samples: [16, 16, 8]           # 8 at the paper's N = 16000: ~30 min of both cores each
results: results/reference
analysis:
  n_max: 48                     # k up to 2 pi 48 / L ~ 8 at N = 2048 (L ~ 38), past the first peak
  tolerance: 1.0e-12
  nu_shells: [1, 16]            # k in [2 pi/L, ~1]: shells 1-16 at N = 16000 (L ~ 106, the paper's window),
  nu_k_max: 1.0                 # and at N = 1024 (L ~ 27) shells 1-4, shell-mean k <= 0.95: k <~ 1 at both (set before
                                # any N = 1024 ensemble was seen); from the estimated L (6.006 shells at
                                # 2048), so every condition of one N shares its shells
  eta_window_fraction: [0.028, 0.236]  # the paper's R in [3, 25] at L ~ 106, as fractions of L
  radii: 16
  field_cutoff: 2.0
  resamples: 2000              # the expanded 95 % interval over 10 samples cuts its tails at 0.86 %:
                                # ~17 draws beyond each end (docs/verdicts.md)
