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
rolling: paper              # "paper": Eq. (rotation) with the lever |r_ij|/2 on both grains;
                            # "radius_weighted": R_i w_i + R_j w_j and torques -R_i F_t, -R_j F_t, the
                            # LAMMPS/LIGGGHTS convention the paper says it ran with (sensitivity test)

# --- integration ---
timestep: 1.0e-4            # [time] MD timestep when adaptive_timestep is off, and the reference
                            # timestep at which the paper's per-step schedule (below) is defined.
                            # The plugin stops the run if it exceeds the Hertz collision time at the
                            # current overlaps / steps_per_collision.  Benchmark (N = 128, P = 10):
                            # 2e-4 is refused at the final overlaps in 3 of 8 packings (safe there:
                            # 1.9e-4); 1e-4 passes in all and agrees with 2.5e-5 within the sample
                            # scatter (README, Benchmarks)
adaptive_timestep: true     # every check_interval steps, use the largest timestep that resolves the
                            # collisions the next stretch can see (src/engine/timestep.py): the
                            # dilute phase (few, shallow contacts, slow grains) then takes far fewer
                            # steps, while the physical schedule (rates per unit time) is unchanged
max_timestep: 2.0e-3        # [time] cap of the adaptive timestep: the drag global_damping * dt stays
                            # ~1e-3 per step and a grain at the dilute phase's speeds (< 1e-2)
                            # moves < 1e-4 of the neighbour skin per step
timestep_safety: 0.5        # fraction of the safe timestep the adaptive timestep uses (the plugin
                            # refuses dt > t_c / steps_per_collision; 0.5 leaves room for overlaps
                            # to grow 16x within one stretch of check_interval steps)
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
# The schedule is physical: rates per unit time and durations in time units.  The
# paper's per-MD-step numbers define it at the reference timestep 1e-4 (the paper does
# not state its timestep; 1e-4 is ours, see above).
initial_packing_fraction: 0.30   # dilute, overlap-free random start (paper: "dilute")
target_pressure: 10.0       # [force/length] paper leaves it open; gives mean overlaps ~1e-3 of
                            # a diameter: jammed, yet Hertz stays in its small-strain regime
pressure_tolerance: 0.05    # relative: the final relaxed P lies within target * (1 +- tol)
strain_rate: 5.0e-4         # [1/time] compression rate (paper: 5e-8 per MD step = 5e-4 per unit
                            # time at the reference timestep); what it measures: see rate_measure
rate_measure: length        # "length": each box side shrinks at this true strain rate (the
                            # paper's "rate" read as LAMMPS fix deform's); "area": the area does
stage_strain: 5.0e-3        # strain of one compression stage, -ln(L_after/L_before) of a side
                            # (paper: 1e5 MD steps at 5e-8 per step).  The stage stops short of
                            # it where the last jammed states predict the target closer, and a
                            # stage that overshoots the target is undone and retried smaller:
                            # the protocol only ever compresses (src/engine/protocol.py)
relaxation: adaptive        # "fixed": every relaxation lasts relaxation_time (paper);
                            # "adaptive": it ends once its purpose is met (at rest or balanced),
                            # checked every check_interval steps, and never runs past
                            # max_relaxation_time
relaxation_time: 50.0       # [time] one relaxation stage, fixed schedule (paper: 5e5 MD steps)
check_interval: 1000        # [steps] between convergence checks and timestep updates
max_relaxation_time: 50.0   # [time] adaptive: cap on one relaxation stage, the paper's fixed duration:
                            # an adaptive relaxation is never longer than the paper's and shorter
                            # when its purpose is met.  Measured (N = 16000, paper's rate, cap 200):
                            # a frictional state at P = 8 crept to P = 2.7 over 200 time units
                            # without settling (residual 0.5), 470 s of wall time for nothing
overshoot_time: 10.0        # [time] adaptive: a relaxation still above the target window after this
                            # long (10 damping times 1/global_damping) ends and its stage is undone;
                            # measured (N = 1024, paper's rate): frictional states at P ~ 100 can
                            # creep for the whole max_relaxation_time without settling
rest_speed_fraction: 0.01   # a dilute (unjammed) relaxation ends when every grain moves slower
                            # than this fraction of the compression's affine speed across a mean
                            # diameter (strain_rate * 0.84: 4.2e-6 at the paper's rate): leftover
                            # motion is then negligible beside what the next stage imposes
relaxed_force_tolerance: 1.0e-4  # max |F_i| / mean contact force that ends an intermediate relaxation
final_force_tolerance: 1.0e-8    # the same for the final state; also bounds max |tau_i| / mean
                                 # |tau_ij|.  Benchmark (N = 128): the balance identities then hold
                                 # to ~2e-9, nothing reported changes between 1e-3 and 1e-8, and
                                 # 1e-9 costs 4x (README, Benchmarks)
max_final_relaxation_time: 500.0 # [time] cap on the final relaxation before compressing on; it runs
                                 # in rounds of at most max_relaxation_time, each ended by the exact
                                 # check of the balance, and is judged on the static residual (the
                                 # net force and torque with the added drag left out).  It gives up
                                 # before the cap when two successive intervals between rounds each
                                 # project the exact check's residual past 3x the time left (slow
                                 # creep, measured at N = 16000: 8-10 % per round of 50 time units;
                                 # engine.protocol.final_relaxation_is_hopeless)
final_damping: 10.0         # [mass/time] global damping of the final relaxation only (fixed cell,
                            # pressure inside the target window): it seeks the nearby mechanical
                            # equilibrium and changes no step before the first final relaxation
                            # (it slows an overdamped creep, which then may not settle).  Measured: at
                            # global_damping 1 some jammed frictional states keep a self-sustained
                            # oscillation (residual ~0.3, grain speeds ~1e-2) for 1000+ time units
                            # (N = 1024 and 16000, at dt = 1.7e-4 and 8e-5 alike); from the same
                            # state 2 decays slowly, 3 reaches 5e-5 in 10 time units, 10 and 30
                            # reach 1e-8 in 2-4 (README, Final relaxation).  It leaves every stage
                            # before the first final relaxation as it was, bit for bit
                            # (tests/test_protocol.py)
jamming_pressure: 1.0e-3    # [force/length] a relaxed state above this pressure is jammed
max_cycles: 2000            # compression cycles (rolled-back ones included) before giving up: the
                            # paper's schedule needs ~100 from phi = 0.3
protocol: standard          # "standard", or "friction_switch" (paper Sec. IV.D): mu = 0 until the
                            # first jammed relaxed state, then mu restored and compression
                            # continued with friction to the target
switch_pressure: 1.0        # [force/length] friction_switch: mu is restored at the first jammed
                            # frictionless state at or below this pressure (stages above it are
                            # undone and retried smaller, aiming at half of it): "from the point
                            # of jamming" (Sec. IV.D).  A tenth of the target: with P^(2/3) ~
                            # phi - phi_J, friction acts over >= 78 % of the compression from
                            # jamming to the target

# --- structure along the compression (issue 11: where do the correlations form?) ---
structure_packing_fractions: [0.45, 0.60, 0.70, 0.76]  # the disk centres are saved at the first
                            # kept relaxed state at or above each of these packing fractions (the
                            # packing file's `structure` dimension): the dilute phase in which the
                            # paper (Sec. IV.D) says the anomaly forms, up to just below the
                            # frictional phi_J ~ 0.78-0.80 (frictionless: 0.84).  A fraction at or
                            # below the start is the start; [] saves none.  A change reruns every
                            # packing (it is a packing parameter), though the dynamics do not change
