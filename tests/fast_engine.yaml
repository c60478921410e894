# Engine settings for the test suite: small fast packings (not the study's physics).
engine:
  initial_packing_fraction: 0.45
  strain_rate: 0.05             # [1/time] 100x the paper's
  stage_strain: 0.01
  global_damping: 5.0
  max_relaxation_time: 10.0
  relaxed_force_tolerance: 1.0e-3
