# Accuracy-against-cost benchmarks and numerical stress tests: `./study.sh benchmarks`
# (rules/benchmarks.smk; outputs in results/benchmarks/, summary in
# results/benchmarks/summary.md).  Another file: --config benchmarks_config=path.
#
# Each sweep varies one knob of the study's engine settings (the `engine:` section of the
# study config, config/config.yaml by default) for one condition, and compares what the
# study reports against the sweep's reference point (its most accurate setting).

size: 128                   # N of the sweeps: the default study's smaller size
seeds: 8                    # packings per sweep point, unless a point says otherwise
condition: {mu: 1.0, model: A, protocol: standard}   # the study's frictional_A
low_k_shells: 2             # "low-k C_ring_11": mean over this many lowest shells

# A fixed DEM timestep [time] (adaptive_timestep off).  The schedule is physical (rates
# per unit time), so every point runs the same protocol.  The reference is the smallest dt.
timestep:
  values: [2.5e-5, 5.0e-5, 1.0e-4, 2.0e-4, 3.0e-4, 5.0e-4]
  # the same, with the plugin's timestep check switched off (steps_per_collision ~ 0):
  # where the dynamics really blow up, and whether the run stops with the cause named
  unchecked_values: [1.0e-3, 2.0e-3, 3.0e-3, 5.0e-3, 1.0e-2]
  unchecked_seeds: 2

# Compression schedules: name -> engine overrides (and seeds).  The first is the
# reference: the paper's schedule (strain rate 5e-4 per unit time, stages of 5e-3,
# fixed relaxations of 50 time units; = 1e5 steps at 5e-8 and 5e5 steps at dt = 1e-4).
schedule:
  paper_fixed: {seeds: 3, engine: {strain_rate: 5.0e-4, relaxation: fixed}}
  paper_rate_adaptive: {seeds: 4, engine: {strain_rate: 5.0e-4}}
  default: {engine: {}}     # the default study: 10x the paper's rate, adaptive relaxations
  default_fixed: {engine: {relaxation: fixed, relaxation_time: 5.0}}
  rate_5e-2_adaptive: {engine: {strain_rate: 5.0e-2}}

# Rate convergence: the paper's protocol (config/engine.yaml alone, not the
# study's engine section) at the paper's rate (reference) and up to 100x faster, mu = 1
# and mu = 0, and the added damping at two values, at N = 1024 where the lowest shells
# reach wavelengths of ~27 diameters: cost, phi_J, phi, z, sliding fraction, low-k
# C_ring_11.  The fastest rate indistinguishable from the paper's is the schedule of a
# reference study.  Long: ~6 h on 2 cores (measured, one core per packing: ~1100 s at the
# paper's rate, 250-450 s at 3-100x, 70-110 s for mu = 0 at 10-100x), less the paper-rate
# packings the reference study has made (reuse, below); it resumes per packing
# (./study.sh results/benchmarks/rate.csv results/benchmarks/rate_N2048.csv).
rate:
  size: 1024
  seeds: 8
  points:
    paper: {strain_rate: 5.0e-4}
    x3: {strain_rate: 1.5e-3}
    x10: {strain_rate: 5.0e-3}
    x30: {strain_rate: 1.5e-2}
    x100: {strain_rate: 5.0e-2}
    paper_damping0.3: {strain_rate: 5.0e-4, global_damping: 0.3}
    x10_damping0.3: {strain_rate: 5.0e-3, global_damping: 0.3}
    mu0_paper: {strain_rate: 5.0e-4, mu: 0.0}
    mu0_x10: {strain_rate: 5.0e-3, mu: 0.0}
    mu0_x100: {strain_rate: 5.0e-2, mu: 0.0}
  # The paper's rate is config/engine.yaml's: these points are the reference study's
  # frictional_A and frictionless packings (config/reference.yaml), bit for bit (measured:
  # the same phi, MD steps and P). Where that study has made a seed's packing, the point's
  # record is made from the file (its engine settings, N and seed checked), not run again.
  reuse: {paper: frictional_A, mu0_paper: frictionless}
  study_packings: results/reference/packings
  # the two slowest rates again at N = 2048 (rate_N2048.csv), against the paper's rate there
  larger: {size: 2048, points: [paper, x3]}

# The adaptive timestep against a fixed dt = 1e-4 on the paper's protocol (its rate and
# stage strain, adaptive relaxations, from phi = 0.45), at sizes where the low-k shells
# say something, same seeds: cost, phi_J, phi, z, P and low-k C_ring_11 side by side.
# Seeds per size: at N = 512 the test in distribution (first 8, then 16 to tell a phi_J
# bias from chance, now 48 for the low-k C_ring_11; ~6 min a seed for both arms on one
# core); 2 at N = 2048, the cost side by side only (a
# fixed-dt packing there is ~3e7 MD steps, ~1.2 h on one core: 8 would take ~10 h of this
# machine beside the reference study).
timestep_control:
  sizes: [512, 2048]
  # 64 at N = 512: 16 pairs left the low-k C_ring_11 inconclusive and ~45 would find a true
  # zero difference equivalent with 80 % power, so 48 were run; those showed shell 1 alone
  # raised by the adaptive timestep (x1.18, nu over shells 1-4 +0.16, both post hoc), and
  # seeds 49-64 are the replication, read alone and pooled (docs/notes/timestep-control.md)
  seeds: {512: 64, 2048: 2}
  # a fixed dt = 1.75e-4 at N = 512: the adaptive timestep's value near the target (1.7-1.8e-4
  # in the logs), to tell whether it explains a lower P of the adaptive arm
  also_fixed: {512: [1.75e-4]}
  also_fixed_seeds: 16   # the diagnostic arm: 16 answer its question (equivalent in phi_J, z, P)
  fixed_timestep: 1.0e-4
  engine: {strain_rate: 5.0e-4, stage_strain: 5.0e-3}
  # Equivalence (benchmarks/equivalence_table.py -> equivalence_timestep_control_N{n}.csv,
  # sizes with >= 3 seeds): each point against each earlier one, two one-sided tests at
  # alpha each side (the 1 - 2 alpha interval of the difference inside +-margin).  Margins
  # declared while the three arms at N = 512 ran, before any comparison of them was made, but
  # with an earlier engine's estimates known (P -0.16 +- 0.06, low-k power +0.15 +- 0.12, a
  # mean of ratios, biased upwards).  Reasons, with the
  # reference at N = 1024 (phi_J 0.793 at mu = 1 against 0.841 at mu = 0, z 2.75 against 3.92):
  equivalence:
    alpha: 0.05
    margins:
      phi_J: 0.004        # a tenth of friction's shift of phi_J, the contrast the study draws
                          # (models A and B differ by less: 0.001)
      phi: 0.004          # the same, at the target
      z: 0.1              # under a tenth of friction's shift of z (A and B: 0.01)
      P: 0.25             # half the target window's half-width: P is the protocol's stopping
                          # criterion, held in 10 +- 5 %, so this tests the landing, not the physics
      low_k_power: 0.25   # a factor 1.25 either way (tested as a log ratio) on shells 1-2; with
                          # shells 3-4 unchanged that moves nu by ~0.18 over shells 1-4, comparable to
                          # model B's distance from nu = 0 at N = 1024 (0.25 [0.08, 0.41]): equivalence
                          # here would not protect that claim, and 16 pairs have little power for it
      C11_low_k: 0.25     # the ensembles' low-k C_ring_11, the same factor and reason
      shell_power: 0.25   # each of the lowest shells alone (a stricter reading of "C_ring_11 at
                          # the two lowest shells"), the same factor; declared after the first 48 pairs had been seen
                          # were made and compared (shell 1 then looked raised), so post hoc

# One packing at the paper's scale with the fastest faithful settings: config/engine.yaml
# alone (the paper's rate and stage strain from its dilute phi = 0.30, adaptive
# relaxations and timestep; not the study's engine section), on MPI ranks, timed; it resumes from its checkpoint, and its wall time adds up over resumes.
# Goal: a paper-faithful N = 16000 packing in <= 1 hour on this 2-core machine.
paper_scale: {n: 16000, seed: 1, ranks: 2, goal_seconds: 3600, engine: {}}

# Equilibrium tolerance (final_force_tolerance: max |F_i| / mean contact force, and the
# same for torques).  The smallest is the reference.
tolerance:
  values: [1.0e-3, 1.0e-4, 1.0e-5, 1.0e-6, 1.0e-7, 1.0e-8, 1.0e-9]

# Extreme but legal inputs (the stress tests too slow for the test suite): each must give
# a valid packing or a refusal that names the cause.  Listed with cost, final state and
# residuals; no reference (they are other physics).  Name -> engine overrides.
extreme:
  seeds: 2
  points:
    mu0: {mu: 0.0}
    mu10_A: {mu: 10.0, model: A}
    mu10_B: {mu: 10.0, model: B}
    P1: {target_pressure: 1.0}
    P1000: {target_pressure: 1000.0}

# The spectrum's fast path against the direct sum (benchmarks/spectrum_fast_path.py).
fast_path: {n: 16000, n_max: 64}

# Speed of the contact-law plugin against stock gran/hertz/history (engine_throughput.py).
throughput: {n: 6400, steps: 4000, repeats: 3, ranks: 2}

# Coverage of the exponents' intervals on synthetic ensembles of known law (interval_coverage.py):
# 200 ensembles per grid, nu and sample count (10: the default study's; 16: the reference's),
# so a coverage of 0.95 is measured to +-0.015; 500 resamples leave ~4 draws beyond each end
# of the expanded interval over 10 samples (enough for a coverage count; ~30 min on one core).
interval_coverage: {ensembles: 200, samples: [10, 16], resamples: 500}

# Interval widths of nu and eta against the number of samples, from the study's own
# spectra of this condition (the `frictional` role), at each of its sizes.
samples: {counts: [3, 5, 7, 10], subsets: 20, resamples: 400}

# The largest N: memory and speed of short runs of the dilute start (benchmarks/large_n.py).
large_n: {sizes: [10000, 100000, 1000000], steps: 200}
