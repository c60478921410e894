# Engine settings for the test suite: small fast packings (not the study's physics).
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
