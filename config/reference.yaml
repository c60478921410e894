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
  # Tests of the protocol choices the paper leaves unstated (docs/reference-study.md, "What
  # could make nu ~ 1"): frictional_A with one choice changed, seeds 1-8 at N = 2048, each
  # seed-paired with frictional_A's.  Not roles: they enter no claim of the paper.  Each
  # also caps its compression cycles at 400 (max_cycles, a bound on cost, not a choice of
  # the protocol): frictional_A takes 100-106, the dilute start ~220, so a packing that
  # reaches 400 is stuck and fails after ~2 h of a core instead of ~10 h at the default 2000
  # (an engine parameter all the same: a change of it reruns the test's packings)
  # 1. the paper's schedule read literally: every relaxation the paper's 5e5 MD steps at
  #    dt = 1e-4 (50 time units), the added damping a drag on velocities alone (fix viscous),
  #    no final relaxation: the packing is the first relaxed state in the target window, as it
  #    is.  A stage whose relaxed state overshoots the window is still undone (the paper does
  #    not say how it lands in a window).  The adaptive timestep stays (equivalent to a fixed 1e-4, docs/notes/timestep-control.md;
  #    a fixed one costs 4x the MD steps).  Its spectra are of the contact stress as it is
  - {name: test_literal_schedule, mu: 1.0, model: A, protocol: standard, sizes: [2048], samples: 8,
     about: "the paper's schedule read literally", engine: {relaxation: fixed, spin_drag: false, final_state: as_relaxed, max_cycles: 400}}
  # 2. the size of the added damping: a tenth, on velocities alone (the two changes the
  #    issue names together: its verdict is on both); the final relaxation as in the
  #    reference (damping 10 on velocities and spins: balanced packings, only the history
  #    differs).  overshoot_time 100 (10 damping times, as 10 at drag 1) lies past the 50-unit
  #    cap on a relaxation, so no relaxation ends early on an overshoot: each runs to rest,
  #    balance or the cap.  Its relaxations before jamming run to the cap, the paper's
  #    length: free spins do not decay without a spin drag, and the rest criterion counts |w| R
  - {name: test_weak_drag, mu: 1.0, model: A, protocol: standard, sizes: [2048], samples: 8,
     about: "a tenth of the added damping, on velocities alone", engine: {global_damping: 0.1, spin_drag: false, overshoot_time: 100.0, max_cycles: 400}}
  # 3. a more dilute start (the paper: "a large two-dimensional box")
  - {name: test_dilute_start, mu: 1.0, model: A, protocol: standard, sizes: [2048], samples: 8,
     about: "a start at phi = 0.10", engine: {initial_packing_fraction: 0.10, max_cycles: 400}}
  # 4. dissipative collisions: gamma_n' = gamma_t' = 4600 gives a normal restitution of 0.90 at
  #    the dilute phase's impact speeds ~1e-3 (0.85-0.94 over 1e-2-1e-4), against 0.999 of the
  #    reference's 50 (engine.contact_law.normal_restitution)
  #    Seeds 1-16, as test 5: with 8 its verdict was undecided at the edge, the paired change of
  #    nu -0.12 [-0.491, 0.19] with the end's Monte Carlo error 0.008 against the margin 0.5
  - {name: test_restitution_0_9, mu: 1.0, model: A, protocol: standard, sizes: [2048], samples: 16,
     about: "a restitution of 0.90 (seeds 9-16 added after the first 8 were seen)", engine: {gamma_n: 4600.0, gamma_t: 4600.0, max_cycles: 400}}
  # 5. a higher target pressure (the paper gives none): 10x.  Seeds 1-16 (paired with all of
  #    frictional_A's): with 8 its change of nu was undecided, +0.22 [-0.12, 0.52] against the
  #    margin 0.5; 8 more cost ~45 min of a core
  - {name: test_pressure_100, mu: 1.0, model: A, protocol: standard, sizes: [2048], samples: 16,
     about: "a target pressure of 100 (seeds 9-16 added after the first 8 were seen)", engine: {target_pressure: 100.0, max_cycles: 400}}
  # 6. a slower compression: a third of the reference's rate per unit time (the paper's rate
  #    per MD step at a larger timestep; its relaxations stay 50 time units at most).  A stage
  #    of 5e-3 strain then lasts 30 time units, and the rest criterion of the dilute
  #    relaxations, tied to the compression's affine speed, is 3x stricter
  - {name: test_slow_compression, mu: 1.0, model: A, protocol: standard, sizes: [2048], samples: 8,
     about: "a third of the compression rate", engine: {strain_rate: 1.6666666666666666e-4, max_cycles: 400}}
  # 7. a follow-up of test 5, added after its result (nu rose by 0.20 [0.04, 0.37] from P = 10
  #    to 100): a target pressure of 1000, whether nu keeps rising with P.  The paper's
  #    L ~ 106 at N = 16000 means phi ~ 0.81, denser than frictional_A's 0.79, and a higher P
  #    is one way to get there (P = 100 reached 0.795).  Seeds 1-16, fixed before any is
  #    made (as tests 4 and 5 ended), none added after; the mean overlap, predicted ~1.3 % of
  #    the contact distance by P^(2/3) from P = 100's 0.27 % (measured: 1.15 %), is still a
  #    small strain
  - {name: test_pressure_1000, mu: 1.0, model: A, protocol: standard, sizes: [2048], samples: 16,
     about: "a target pressure of 1000 (a follow-up added after test_pressure_100's result)", engine: {target_pressure: 1000.0, max_cycles: 400}}
sizes: [1024, 2048, 16000]
samples: [16, 16, 8]           # 8 at the paper's N = 16000: 1.3-2.5 h of both cores each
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
