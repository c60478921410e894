# Default parameters of the simulation engine (contact law and jamming protocol).
# Units: the paper's (Sec. II): mass of a disk = 1, lengths as the radii below, time in
# the unit that goes with k_n' = 2e6 (1/sqrt(k_n) in the paper).  Pressure is 2D
# (force per length).  Every value the paper leaves open says why it was chosen.
# A study config overrides any of these under its `engine:` key.

# --- grains (paper Sec. II) ---
radius_small: 0.35          # [length] R_1, half of the disks (paper)
radius_large: 0.49          # [length] R_2, the other half (paper)

# --- contact law, Eqs. (forces), (Coulomb), (Ft) ---
kn: 2.0e+6                  # [force/length^1.5] k_n' (paper: k_n = k_t = 2e6)
kt: 2.0e+6                  # [force/length^1.5] k_t' (paper)
gamma_n: 50.0               # [mass/(time length^0.5)] gamma_n'; paper leaves it open. With
                            # sqrt(Delta R) ~ 1e-2 at the target pressure this damps a
                            # contact's normal vibration within a few periods (restitution ~0.5).
gamma_t: 50.0               # [mass/(time length^0.5)] gamma_t'; as gamma_n' (paper leaves it open)
mu: 1.0                     # Coulomb coefficient (paper: mostly mu = 1; mu = 0 is frictionless)
model: A                    # A: abrupt Coulomb limit; B: smooth limit, Eq. (Ft)
coulomb_cap: elastic        # the cap is mu times the elastic normal force k_n Delta ("elastic"),
                            # or mu times elastic + damping ("total", as LAMMPS's gran styles).
                            # Elastic: at rest both agree; elastic keeps the cap independent of
                            # the velocity, so a slipping contact cannot be pushed past it by damping.

# --- integration ---
timestep: 1.0e-4            # [time] MD timestep; the plugin stops the run if it exceeds the Hertz
                            # collision time at the current overlaps / steps_per_collision.
                            # Benchmark (N = 128, P = 10): 2e-4 is refused at the final overlaps
                            # in 3 of 8 packings (safe there: 1.9e-4); 1e-4 passes in all and
                            # agrees with 2.5e-5 within the sample scatter (README, Benchmarks)
steps_per_collision: 20     # minimum MD steps per Hertz collision (half period of the stiffest
                            # contact mode, normal or tangential+rotational); 20 keeps the
                            # velocity-Verlet energy error of a collision below ~1%
max_overlap: 0.2            # overlap / smaller radius that counts as a blown-up run (the target
                            # pressure gives ~1e-3); far above any legal state
check_every: 200            # [steps] how often the plugin reduces its checks over MPI ranks
global_damping: 1.0         # [mass/time] "added damping" of the paper: fix viscous (and
                            # viscous/sphere on spins, scaled by R^2), so that rattlers and the
                            # dilute gas come to rest; ~1/100 of the contact frequency at the target

# --- protocol (paper Sec. II): compression cycles to the target pressure ---
initial_packing_fraction: 0.30   # dilute, overlap-free random start (paper: "dilute")
target_pressure: 10.0       # [force/length] paper leaves it open; gives mean overlaps ~1e-3 of
                            # a diameter: jammed, yet Hertz stays in its small-strain regime
pressure_tolerance: 0.05    # relative: the final relaxed P lies within target * (1 +- tol)
compression_rate: 5.0e-8    # per MD step (paper: 5e-8); what it measures: see rate_measure
rate_measure: length        # "length": each box side shrinks by this fraction per step
                            # (LAMMPS fix deform erate); "area": the area does
compression_steps: 100000   # [steps] one compression stage (paper: 1e5)
relaxation_steps: 500000    # [steps] one relaxation stage (paper: 5e5)
relaxation: adaptive        # "fixed": every relaxation runs relaxation_steps (paper);
                            # "adaptive": it ends once its purpose is met (at rest and balanced),
                            # checked every check_interval steps, and never runs past
                            # max_relaxation_steps
check_interval: 2000        # [steps] adaptive relaxation: steps between convergence checks
max_relaxation_steps: 2000000  # [steps] adaptive: cap on one relaxation stage
rest_speed: 1.0e-6          # [length/time] "at rest": every grain slower than this (dilute gas)
relaxed_force_tolerance: 1.0e-4  # max |F_i| / mean contact force that ends an intermediate relaxation
final_force_tolerance: 1.0e-8    # the same for the final state; also bounds max |tau_i| / mean
                                 # |tau_ij|.  Benchmark (N = 128): the balance identities then hold
                                 # to ~2e-9, nothing reported changes between 1e-3 and 1e-8, and
                                 # 1e-9 costs 4x (README, Benchmarks)
max_final_relaxation_steps: 5000000  # [steps] cap on the final relaxation before giving up
jamming_pressure: 1.0e-3    # [force/length] a relaxed state above this pressure is jammed
                            # (friction-switch protocol: where mu is switched back on)
max_cycles: 400             # compression cycles before the run gives up
protocol: standard          # "standard" or "friction_switch" (mu = 0 until jamming, paper Sec. IV.C)
