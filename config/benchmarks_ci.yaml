# Tiny benchmark target for the test suite (with --configfile config/ci.yaml):
# every benchmark rule, table and plot in a few minutes; the numbers mean nothing.
#   ./study.sh benchmarks --configfile config/ci.yaml --config benchmarks_config=config/benchmarks_ci.yaml
size: 32
seeds: 3
condition: {mu: 1.0, model: A, protocol: standard}
low_k_shells: 1
timestep:
  values: [5.0e-5, 1.0e-4]
  unchecked_values: [2.0e-3, 5.0e-2]   # the second blows up
  unchecked_seeds: 1
schedule:
  default: {engine: {}}
  rate_5e-1_adaptive: {engine: {strain_rate: 0.5, stage_strain: 0.02}}
timestep_control: {sizes: [32], seeds: 3, fixed_timestep: 1.0e-4, engine: {},
                   equivalence: {alpha: 0.05, margins: {phi_J: 0.004, phi: 0.004, z: 0.1, P: 0.25,
                                                        low_k_power: 0.25, C11_low_k: 0.25}}}
# ci_study is the ci study's frictional_A schedule: at N = 64 its records are read from the
# study's packings (reuse), not run again
rate: {size: 32, seeds: 2, points: {x100: {strain_rate: 0.05, initial_packing_fraction: 0.45},
                                    mu0_x100: {strain_rate: 0.05, initial_packing_fraction: 0.45, mu: 0.0},
                                    ci_study: {initial_packing_fraction: 0.45, strain_rate: 0.05, stage_strain: 0.01,
                                               global_damping: 5.0, max_relaxation_time: 10.0,
                                               relaxed_force_tolerance: 1.0e-3}},
       reuse: {ci_study: frictional_A}, study_packings: results/packings, larger: {size: 64, points: [ci_study]}}
paper_scale: {n: 64, seed: 1, ranks: 2, goal_seconds: 3600,
              engine: {strain_rate: 0.05, stage_strain: 0.01, initial_packing_fraction: 0.45, global_damping: 5.0}}
tolerance:
  values: [1.0e-6, 1.0e-8]
extreme: {seeds: 1, points: {mu10_B: {mu: 10.0, model: B}}}
fast_path: {n: 400, n_max: 8}
throughput: {n: 400, steps: 200, repeats: 1, ranks: 2}
samples: {counts: [2], subsets: 2, resamples: 50}
interval_coverage: {ensembles: 2, samples: [5], resamples: 20}
large_n: {sizes: [1000, 4000], steps: 20}
