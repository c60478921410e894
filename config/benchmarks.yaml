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

# The DEM timestep [time].  Step-counted settings (compression_steps, check_interval,
# relaxation caps) and the compression rate per step are rescaled with dt, so that every
# point runs the same physical protocol.  The reference is the smallest dt.
timestep:
  values: [2.5e-5, 5.0e-5, 1.0e-4, 2.0e-4, 3.0e-4, 5.0e-4]
  # the same, with the plugin's timestep check switched off (steps_per_collision ~ 0):
  # where the dynamics really blow up, and whether the run stops with the cause named
  unchecked_values: [1.0e-3, 2.0e-3, 3.0e-3, 5.0e-3, 1.0e-2]
  unchecked_seeds: 2

# Compression schedules: name -> engine overrides (and seeds).  The first is the
# reference: the paper's schedule (1e5 steps at 5e-8 per step, 5e5 relaxation steps).
schedule:
  paper_fixed: {seeds: 3, engine: {compression_rate: 5.0e-8, compression_steps: 100000, relaxation: fixed,
                                   relaxation_steps: 500000}}
  paper_rate_adaptive: {seeds: 4, engine: {compression_rate: 5.0e-8, compression_steps: 100000}}
  rate_5e-7_adaptive: {engine: {compression_rate: 5.0e-7, compression_steps: 20000}}
  default: {engine: {}}     # the default study: 5e-6 per step, 2000 steps a cycle, adaptive
  default_fixed: {engine: {relaxation: fixed, relaxation_steps: 50000}}
  rate_5e-5_adaptive: {engine: {compression_rate: 5.0e-5, compression_steps: 200, check_interval: 200}}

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

# Interval widths of nu and eta against the number of samples, from the study's own
# spectra of this condition (the `frictional` role), at each of its sizes.
samples: {counts: [3, 5, 7, 10], subsets: 20, resamples: 400}

# The largest N: memory and speed of short runs of the dilute start (benchmarks/large_n.py).
large_n: {sizes: [10000, 100000, 1000000], steps: 200}
