# Default parameters of the simulation engine: the contact law and the jamming protocol.
# Units are the paper's (Sec. II): the mass of a disk is 1, lengths are those of the radii
# below, time goes with k_n' = 2e6 (1/sqrt(k_n) in the paper); pressure is 2D (force per
# length).  Each value the paper leaves open says why it was chosen; the measurements
# behind them are in docs/benchmarks.md and docs/notes/.
#
# A study config may override any key here in its `engine:` section, except mu, model and
# protocol, which belong to its conditions (conditions: mu, model, protocol; a condition
# may also set rolling).  The engine checks every key and value when a packing starts.
# Keys that are easily confused are listed side by side in docs/configuration.md.

# --- grains (paper Sec. II) ---
radius_small: 0.35          # [length] R_1, half of the disks (paper)
radius_large: 0.49          # [length] R_2, the other half (paper)

# --- contact law, Eqs. (forces), (Coulomb), (Ft) ---
kn: 2.0e+6                  # [force/length^1.5] k_n' (paper: k_n = k_t = 2e6)
kt: 2.0e+6                  # [force/length^1.5] k_t' (paper)
gamma_n: 50.0               # [mass/(time length^0.5)] gamma_n', normal damping; the paper leaves it
                            # open.  Collisions are nearly elastic with it: a two-disk normal
                            # collision under Eq. (forces) rebounds with restitution 0.997, 0.9988
                            # and 0.9995 at impact speeds 1e-1, 1e-3 and 1e-5 (R 0.35 on 0.49;
                            # engine.contact_law.normal_restitution); what dissipates is global_damping
gamma_t: 50.0               # [mass/(time length^0.5)] gamma_t', tangential damping; as gamma_n'
mu: 1.0                     # Coulomb coefficient (paper: mostly 1; 0 is frictionless).  Set per condition
model: A                    # Coulomb limit reached abruptly (A) or smoothly, Eq. (Ft) (B).  Set per condition
coulomb_cap: elastic        # the cap is mu times the elastic normal force k_n Delta ("elastic") or
                            # mu times elastic + damping ("total", as LAMMPS's gran styles).  At rest
                            # both agree; "elastic" keeps the cap independent of the velocity, so
                            # damping cannot push a slipping contact past it
rolling: paper              # "paper": Eq. (rotation), lever |r_ij|/2 on both grains; "radius_weighted":
                            # R_i w_i + R_j w_j and levers R_i, R_j, the LAMMPS/LIGGGHTS convention the
                            # paper says it ran with (a sensitivity test)

# --- integration ---
timestep: 1.0e-4            # [time] the MD timestep when adaptive_timestep is off, and the reference
                            # timestep at which the paper's per-step schedule is read (the paper does
                            # not state its own); the fixed timestep the adaptive one is tested against
adaptive_timestep: true     # every check_interval steps, take the largest timestep that resolves the
                            # collisions the next stretch can see (src/engine/timestep.py).  The dilute
                            # phase then takes far fewer steps; the schedule per unit time is unchanged.
                            # Equivalent to a fixed 1e-4 at N = 512 (docs/notes/timestep-control.md)
max_timestep: 2.0e-3        # [time] cap of the adaptive timestep: the drag global_damping * dt stays
                            # <= 2e-3 per step, and a grain at the dilute phase's speeds (< 1e-2)
                            # moves < 1e-4 of the neighbour skin per step
timestep_safety: 0.5        # fraction of the safe timestep that the adaptive timestep uses: room for
                            # overlaps to grow 16x within one check_interval
steps_per_collision: 20     # minimum MD steps per Hertz collision (half period of the stiffest contact
                            # mode); the plugin refuses a larger timestep.  20 keeps velocity Verlet's
                            # energy error over a collision below ~1 %
max_overlap: 0.2            # overlap / smaller radius that counts as a blown-up run (the target gives
                            # ~1e-3): far above any legal state
check_every: 200            # [MD steps] how often the plugin reduces its safety checks (timestep,
                            # overlaps, non-finite forces) over the MPI ranks; not check_interval
global_damping: 1.0         # [mass/time] the paper's "added damping": a drag on velocities (fix viscous)
                            # and on spins (viscous/sphere, scaled by R^2), so that rattlers and the
                            # dilute gas come to rest; ~1/240 of a contact's angular frequency at the
                            # target (k_n ~ 3e4, reduced mass 1/2)
spin_drag: true             # whether the added damping also drags spins (fix viscous/sphere); false: a
                            # drag on velocities alone, as LAMMPS's fix viscous is, the paper's literal
                            # "added damping".  Spins then lose energy only in contacts.  A protocol test;
                            # the final relaxation (final_damping) drags spins either way

# --- protocol (paper Sec. II): compression cycles to the target pressure ---
# The schedule is physical, rates per unit time and durations in time units; the paper's
# numbers per MD step define it at the reference timestep above.
initial_packing_fraction: 0.30   # dilute, overlap-free random start (paper: "a large two-dimensional box")
target_pressure: 10.0       # [force/length] the paper gives no value; mean overlaps ~1e-3 of a
                            # diameter: jammed, with Hertz in its small-strain regime
pressure_tolerance: 0.05    # relative: the final P lies within target_pressure * (1 +- tol)
strain_rate: 5.0e-4         # [1/time] compression rate: the paper's 5e-8 per MD step at the reference
                            # timestep.  No faster rate converges phi_J (docs/notes/rate-convergence.md)
rate_measure: length        # "length": each side shrinks at this true strain rate (the paper's "rate"
                            # read as LAMMPS fix deform's); "area": the area does
stage_strain: 5.0e-3        # strain of one compression stage, -ln(L_after / L_before) of a side (the
                            # paper's 1e5 MD steps at 5e-8 per step).  A stage stops short where the
                            # last jammed states predict the target closer; one that overshoots is
                            # undone and retried smaller, so the protocol only compresses
relaxation: adaptive        # "fixed": every relaxation lasts relaxation_time (the paper's schedule);
                            # "adaptive": it ends once its purpose is met (grains at rest, or forces
                            # balanced), checked every check_interval, never past max_relaxation_time
relaxation_time: 50.0       # [time] one relaxation under "fixed" (the paper's 5e5 MD steps)
check_interval: 1000        # [MD steps] between the protocol's convergence checks and timestep updates;
                            # not check_every
max_relaxation_time: 50.0   # [time] under "adaptive", the cap on one relaxation: the paper's fixed
                            # length, so an adaptive relaxation is never longer than the paper's
overshoot_time: 10.0        # [time] under "adaptive", a relaxation still above the target window after
                            # this long (10 damping times) ends and its stage is undone: frictional
                            # states far above the target can creep without settling
rest_speed_fraction: 0.01   # a relaxation before jamming ends when every grain moves slower than this
                            # fraction of the compression's affine speed across a mean diameter
                            # (4.2e-6 at the paper's rate): negligible beside the next stage's motion
relaxed_force_tolerance: 1.0e-4  # max |F_i| / mean contact force that ends a relaxation of a jammed state
final_force_tolerance: 1.0e-8    # the same for the final state, and for max |tau_i| / mean |tau_ij|: the
                                 # balance identities then hold far below any statistical error
                                 # (docs/benchmarks.md, tolerance)
max_final_relaxation_time: 500.0 # [time] cap on the final relaxation of a state in the target window; it
                                 # runs in rounds of at most max_relaxation_time, each ended by the exact
                                 # balance check, and gives up early when the residual's decay projects
                                 # past 3x the time left (engine.protocol.final_relaxation_is_hopeless);
                                 # the protocol then compresses on
final_state: balanced       # what the packing is: "balanced", the state in the target window after a
                            # final relaxation at final_damping to final_force_tolerance, grains
                            # stopped; "as_relaxed", the first relaxed state in the window taken as it
                            # is (velocities, spins and residual forces kept; no final relaxation), the
                            # paper's schedule read literally.  A protocol test: its packings fail the
                            # balance that the spectra's identities assume, and the checks say so
final_damping: 10.0         # [mass/time] global damping of the final relaxation only (fixed cell, P in
                            # the window): at global_damping 1 a quarter of the balanced frictional
                            # states are unstable and oscillate (docs/notes/final-relaxation.md).  It
                            # changes no stage before the first final relaxation
jamming_pressure: 1.0e-3    # [force/length] a relaxed state above this pressure is jammed
max_cycles: 2000            # compression cycles, undone ones included, before giving up (the paper's
                            # schedule needs ~100 from phi = 0.30)
protocol: standard          # "standard", or "friction_switch" (Sec. IV.D): mu = 0 until the first
                            # jammed relaxed state, then mu restored and compressed on.  Set per condition
switch_pressure: 1.0        # [force/length] friction_switch: mu is restored at the first jammed
                            # frictionless state at or below this P ("from the point of jamming",
                            # Sec. IV.D); a tenth of the target, so friction acts over >= 78 % of the
                            # compression from jamming to the target

# --- structure along the compression (where do the correlations form? Sec. IV.D) ---
structure_packing_fractions: [0.45, 0.60, 0.70, 0.76]  # the disk centres are saved at the first relaxed
                            # state at or above each: the dilute phase in which the paper says the
                            # anomaly forms, up to just below the frictional phi_J ~ 0.79.  A fraction
                            # at or below the start is the start; [] saves none.  A change reruns every
                            # packing (it is a packing parameter), though the dynamics do not change
