"""Every LAMMPS command of the engine: build a 2D periodic disk system, run it, deform
its cell, and read its state back.

Particles are LAMMPS atoms with tag = index + 1; every array here is ordered by
particle index, gathered over all MPI ranks.  One atom type per distinct radius
(types only carry the radius; all disks have mass 1).  Units: the study's
(``config/engine.yaml``).
"""

from __future__ import annotations

import ctypes
import weakref
from dataclasses import dataclass

import numpy as np

from .contact_law import LawParameters
from .plugin_abi import (
    BLOW_UP_CAUSES,
    COLLISION_TIME_VARIABLE,
    HISTORY_FIX,
    MAXCONTACT,
    PAIR_STYLE,
    PARTNER_ARRAY,
    TANGENTIAL_ARRAY,
    TIMESTEP_REFUSAL,
)
from .state import DiskState, Snapshot, StabilityChecks

_HISTORY_FIX_COMMAND = (f"fix {HISTORY_FIX} all property/atom d2_{PARTNER_ARRAY} {MAXCONTACT} "
                        f"d2_{TANGENTIAL_ARRAY} {MAXCONTACT} ghost no")


@dataclass
class Monitor:
    """What the protocol checks, read from LAMMPS's thermo output at the end of a run."""

    step: int
    pressure: float  # virial pressure [force/length]
    contacts: float
    sliding: float
    max_force: float  # max_i |F_i| [force]
    max_torque: float  # max_i |tau_i| [force length]
    max_speed: float  # max_i max(|v_i|, |w_i| R_i) [length/time]
    max_static_force: float  # max_i |F_i + gamma v_i|: the net force without the added drag [force]
    max_static_torque: float  # max_i |tau_i + gamma' w_i| [force length]
    area: float  # cell area [length^2]
    collision_time: float  # Hertz collision time at the last stability check of the run (0: no contact)


# the protocol's schedule: many short runs, recorded in the packing file's trace instead
SCHEDULE_COMMANDS = ("run ", "timestep ", f"variable {COLLISION_TIME_VARIABLE} ", "fix hm_deform ", "unfix hm_deform",
                     "velocity all set", "set group all omega")


# the input deck of each LAMMPS instance being recorded (kept here, not on the instance)
_DECKS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def start_input_deck(lmp) -> None:
    """Record from now on the commands that define the system (not the schedule's runs)."""
    _DECKS[lmp] = ["# LAMMPS commands issued by src/engine/lammps_system.py; atoms, velocities and",
                   "# contact histories are set through the library interface (create_atoms, scatter);",
                   "# the schedule's run/timestep/deform commands are the packing file's trace"]


def input_deck(lmp) -> str:
    return "\n".join(_DECKS.get(lmp, []))


def command(lmp, text: str) -> None:
    """``lmp.command(text)``, recorded in the input deck unless it is part of the schedule."""
    lmp.command(text)
    deck = _DECKS.get(lmp)
    if deck is not None and not text.startswith(SCHEDULE_COMMANDS):
        deck.append(text)


def world_rank(lmp) -> int:
    """This process's MPI rank in the LAMMPS instance."""
    return int(lmp.extract_setting("world_rank"))


def world_size(lmp) -> int:
    """Number of MPI ranks the LAMMPS instance runs on."""
    return int(lmp.extract_setting("world_size"))


def lammps_version(lmp) -> str:
    """LAMMPS's version number (e.g. 20240829), as written to the packing file."""
    return str(lmp.version())


def write_data(lmp, path) -> None:
    """A LAMMPS data file of the current state (readable by OVITO)."""
    command(lmp, f"write_data {path}")


def pair_style_command(law: LawParameters, checks: StabilityChecks) -> str:
    """The ``pair_style hertz/mindlin/2d`` command for these parameters."""
    return (
        f"pair_style {PAIR_STYLE} kn {float(law.kn)!r} kt {float(law.kt)!r} gamma_n {float(law.gamma_n)!r} "
        f"gamma_t {float(law.gamma_t)!r} mu {float(law.mu)!r} model {law.model} cap {law.cap} rolling {law.rolling} "
        f"steps_per_collision {float(checks.steps_per_collision)!r} max_overlap {float(checks.max_overlap)!r} "
        f"check_every {int(checks.check_every)}"
    )


def _double_array(values: np.ndarray):
    flat = np.ascontiguousarray(values, dtype=float).ravel()
    return (ctypes.c_double * flat.size)(*flat)


def _int_array(values: np.ndarray):
    flat = np.ascontiguousarray(values, dtype=np.int32).ravel()
    return (ctypes.c_int * flat.size)(*flat)


def create_system(lmp, state: DiskState, law: LawParameters, checks: StabilityChecks, timestep: float,
                  integrate_rotation: bool = True) -> None:
    """Define box, disks (mass 1, moment of inertia m R^2/2), contact law and integrator."""
    lx, ly = state.box
    radii_types = np.unique(state.radii)
    types = np.searchsorted(radii_types, state.radii) + 1
    n = state.n_particles
    for text in (
        "units lj",
        "dimension 2",
        "atom_style sphere",
        "atom_modify map array",
        "boundary p p p",
        "newton off",  # the plugin updates the history of the grains each rank owns
        "comm_modify vel yes",  # the history needs the velocities of ghost grains
        f"region cell block 0 {float(lx)!r} 0 {float(ly)!r} -0.5 0.5",
        f"create_box {len(radii_types)} cell",
        _HISTORY_FIX_COMMAND,
    ):
        command(lmp, text)
    positions = np.zeros((n, 3))
    positions[:, :2] = np.mod(state.positions, state.box)
    lmp.create_atoms(n, list(range(1, n + 1)), [int(t) for t in types], positions.ravel().tolist())
    for t, radius in enumerate(radii_types, start=1):
        command(lmp, f"set type {t} diameter {float(2.0 * radius)!r}")
    command(lmp, "set type * mass 1.0")
    write_dynamic_state(lmp, state)
    define_dynamics(lmp, law, checks, timestep, integrate_rotation)


def define_dynamics(lmp, law: LawParameters, checks: StabilityChecks, timestep: float,
                    integrate_rotation: bool = True) -> None:
    """Contact law, neighbour lists, integrator and the computes the driver reads."""
    command(lmp, pair_style_command(law, checks))
    command(lmp, "pair_coeff * *")
    command(lmp, "neighbor 0.1 bin")  # skin [length]: a tenth of the small diameter's scale
    command(lmp, "neigh_modify delay 0 every 1 check yes")
    # nve/sphere with 'disc': moment of inertia m R^2 / 2; nve alone freezes rotation
    command(lmp, "fix integrate all nve/sphere disc" if integrate_rotation else "fix integrate all nve")
    command(lmp, "fix planar all enforce2d")
    set_timestep(lmp, timestep)
    command(lmp, f"compute contacts all pair {PAIR_STYLE}")
    command(lmp, "compute virial_pressure all pressure NULL virial")
    command(lmp, f"variable {COLLISION_TIME_VARIABLE} internal 0.0")


def set_contact_law(lmp, law: LawParameters, checks: StabilityChecks) -> None:
    """Change the contact law's settings (the friction switch); the history is kept."""
    command(lmp, pair_style_command(law, checks))


def set_timestep(lmp, timestep: float) -> None:
    command(lmp, f"timestep {float(timestep)!r}")


def define_monitors(lmp, damping: float, spin_damping: float) -> None:
    """The added damping of the paper and the reductions :func:`read_monitor` reads.

    ``damping`` [mass/time]: drag -gamma v on velocities; ``spin_damping``: drag on spins
    (LAMMPS ``fix viscous/sphere``)."""
    for text in (
        "variable hm_f atom sqrt(fx*fx+fy*fy)",
        "compute hm_spin all property/atom tqz omegaz",
        "variable hm_t atom abs(c_hm_spin[1])",
        "variable hm_vt atom sqrt(vx*vx+vy*vy)",
        "variable hm_vr atom abs(c_hm_spin[2])*radius",
        "variable hm_v atom 0.5*(v_hm_vt+v_hm_vr+abs(v_hm_vt-v_hm_vr))",  # max of the two
    ):
        command(lmp, text)
    set_damping(lmp, damping, spin_damping)  # the drag, and the static force and torque variables
    for text in (
        "compute hm_max all reduce max v_hm_f v_hm_t v_hm_v v_hm_fs v_hm_ts",
        "thermo_style custom step c_virial_pressure c_contacts[1] c_contacts[2] "
        "c_hm_max[1] c_hm_max[2] c_hm_max[3] c_hm_max[4] c_hm_max[5] vol",
        "thermo_modify norm no lost error",
        "thermo 1000000000",  # thermo output at the end of each run only: the driver reads it then
    ):
        command(lmp, text)


def set_damping(lmp, damping: float, spin_damping: float) -> None:
    """The added damping: drag -gamma v on velocities (``damping`` [mass/time]) and on
    spins (``spin_damping``); redefining a fix under its ID replaces it in place.  Also
    the monitor's static force and torque, the net ones with this drag added back (in
    overdamped creep the net force is ~0 while the contacts are far from balance)."""
    command(lmp, f"fix hm_drag all viscous {float(damping)!r}")
    command(lmp, f"fix hm_spin_drag all viscous/sphere {float(spin_damping)!r}")
    command(lmp, f"variable hm_fs atom sqrt((fx+{float(damping)!r}*vx)^2+(fy+{float(damping)!r}*vy)^2)")
    command(lmp, f"variable hm_ts atom abs(c_hm_spin[1]+{float(spin_damping)!r}*c_hm_spin[2])")


def run(lmp, steps: int) -> None:
    """``steps`` MD steps; the collision time of this run's checks is read by :func:`read_monitor`."""
    command(lmp, f"variable {COLLISION_TIME_VARIABLE} internal 0.0")
    command(lmp, f"run {int(steps)}")


def deform_and_run(lmp, factor: float, steps: int) -> None:
    """Scale both cell sides by ``factor`` uniformly over ``steps`` MD steps (positions
    remapped affinely), then remove the deformation."""
    command(lmp, f"fix hm_deform all deform 1 x scale {float(factor)!r} y scale {float(factor)!r} remap x")
    run(lmp, steps)
    command(lmp, "unfix hm_deform")


def center_cell(lmp) -> None:
    """Translate the cell and every grain so that the cell is centred on the origin.

    Why: a coordinate x is resolved to ulp(|x|), and a contact force to its stiffness
    times that.  The compression scales the cell about its centre, which stays at
    (L_0/2, L_0/2) of the dilute initial cell, so that the grains' coordinates reach
    ~(L_0 + L)/2; centred, they stay below L/2.  Measured (N = 1024, fixed cell,
    damping 10): the floor of max_i |F_i| falls from 0.8-1.0e-9 to 0.3-0.4e-9 of the mean
    contact force (median 1.9e-10 to 5.9e-11).  The bounds come out exactly symmetric
    (and stay so under the compression's scaling about the centre), so a second call
    moves nothing."""
    translate_cell(lmp, (0.0, 0.0))


def translate_cell(lmp, centre: tuple[float, float]) -> None:
    """Move the cell, and every grain with it, so that the cell's centre is ``centre``
    [length]; the cell's sides are kept (exactly, about the origin).  Relative positions
    change only by the roundoff of the translation."""
    (xlo, ylo, _), (xhi, yhi, _) = lmp.extract_box()[:2]
    cx, cy = float(centre[0]), float(centre[1])
    half = (0.5 * (xhi - xlo), 0.5 * (yhi - ylo))
    if abs(cx - 0.5 * (xlo + xhi)) <= 1e-12 * half[0] and abs(cy - 0.5 * (ylo + yhi)) <= 1e-12 * half[1]:
        return  # already there (to roundoff: the compression scales about the centre)
    low = (cx - half[0], cy - half[1])
    # change_box refuses to run between read_restart and the first run: a run of no
    # steps claims the restart's per-atom data and moves nothing
    command(lmp, "run 0 post no")
    command(lmp, f"change_box all x final {low[0]!r} {cx + half[0]!r} "
                 f"y final {low[1]!r} {cy + half[1]!r} units box")
    command(lmp, f"displace_atoms all move {float(low[0] - xlo)!r} {float(low[1] - ylo)!r} 0.0 units box")


# LAMMPS's library constants (lammps.constants), not imported: the lammps module is loaded
# only once MPICH is (runtime.start_lammps)
LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR, LMP_TYPE_VECTOR = 0, 0, 1


def read_monitor(lmp) -> Monitor:
    """The monitors of the current state, as the thermo output at the end of the last run
    (or ``run 0``) computed them.  Read from the computes themselves: LAMMPS's
    ``last_thermo()`` keeps the previous run's values after a ``run 0`` at the same
    timestep (after a rollback, the overshoot's), though the computes are evaluated anew."""
    contacts = lmp.numpy.extract_compute("contacts", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR)
    largest = lmp.numpy.extract_compute("hm_max", LMP_STYLE_GLOBAL, LMP_TYPE_VECTOR)
    return Monitor(step=int(lmp.get_thermo("step")),
                   pressure=float(lmp.extract_compute("virial_pressure", LMP_STYLE_GLOBAL, LMP_TYPE_SCALAR)),
                   contacts=float(contacts[0]), sliding=float(contacts[1]),
                   max_force=float(largest[0]), max_torque=float(largest[1]), max_speed=float(largest[2]),
                   max_static_force=float(largest[3]), max_static_torque=float(largest[4]),
                   area=float(lmp.get_thermo("vol")),
                   collision_time=float(lmp.extract_variable(COLLISION_TIME_VARIABLE)))


def refresh(lmp) -> None:
    """Evaluate forces and monitors of the current state without moving it."""
    command(lmp, "run 0")


def stop_motion(lmp) -> None:
    """Zero velocities and spins, then evaluate the forces of the static state."""
    command(lmp, "velocity all set 0.0 0.0 0.0")
    command(lmp, "set group all omega 0.0 0.0 0.0")
    refresh(lmp)


def write_restart(lmp, path) -> None:
    command(lmp, f"write_restart {path}")


class BlowUpError(RuntimeError):
    """The dynamics blew up; the message names the cause and a safe timestep."""


def is_timestep_failure(error: Exception) -> bool:
    """A blow-up or the plugin's timestep refusal: resuming the run would fail again."""
    return isinstance(error, BlowUpError) or TIMESTEP_REFUSAL in str(error)


def explain_blow_up(error: Exception, lmp, timestep: float, steps_per_collision: float,
                    default_steps_per_collision: float) -> Exception:
    """``error`` itself, or, if it says the dynamics blew up, a :class:`BlowUpError` that adds
    the safe timestep implied by the last stability check passed: the Hertz collision
    time then, divided by ``steps_per_collision`` (by the default of config/engine.yaml
    when the check was switched off, below 1 step per collision)."""
    message = (str(error).strip().splitlines() or [type(error).__name__])[0]
    if not any(cause in message for cause in BLOW_UP_CAUSES):
        return error
    try:
        collision_time = float(lmp.extract_variable(COLLISION_TIME_VARIABLE))
    except Exception:  # the instance may be unusable after the error
        collision_time = 0.0
    steps = steps_per_collision if steps_per_collision >= 1.0 else default_steps_per_collision
    if collision_time > 0.0:
        advice = (f"at the last stability check passed the Hertz collision time was {collision_time:.4g}, "
                  f"so a safe timestep is dt <= {collision_time / steps:.3g} ({steps:g} steps per collision) "
                  "at the overlaps of that check (denser states need less)")
    else:
        advice = "no stability check with contacts had passed yet: reduce the timestep"
    if steps_per_collision < 1.0:
        advice += (f"; the timestep check was off (steps_per_collision = {steps_per_collision:g}): with it on, "
                   "the run stops with the safe value as soon as the timestep is too large")
    return BlowUpError(f"{message}: the run blew up at dt = {timestep:g}; {advice}")


def restore_system(lmp, restart_file, law: LawParameters, checks: StabilityChecks, timestep: float) -> None:
    """Read a LAMMPS restart file written from a system made by :func:`create_system`.

    The contact histories come back with the ``fix property/atom`` that holds them,
    which must be defined again, with the same ID, right after ``read_restart``."""
    command(lmp, f"read_restart {restart_file}")
    command(lmp, _HISTORY_FIX_COMMAND)
    command(lmp, "newton off")
    command(lmp, "comm_modify vel yes")
    define_dynamics(lmp, law, checks, timestep)


def write_dynamic_state(lmp, state: DiskState) -> None:
    """Scatter velocities, angular velocities and contact histories into LAMMPS."""
    n = state.n_particles
    v = np.zeros((n, 3))
    v[:, :2] = state.velocities
    w = np.zeros((n, 3))
    w[:, 2] = state.omegas
    lmp.scatter("v", 1, 3, _double_array(v))
    lmp.scatter("omega", 1, 3, _double_array(w))
    lmp.scatter(f"d2_{PARTNER_ARRAY}", 1, MAXCONTACT, _double_array(state.partners))
    lmp.scatter(f"d2_{TANGENTIAL_ARRAY}", 1, MAXCONTACT, _double_array(state.tangential_displacement))


def _gather(lmp, name: str, count: int, n: int) -> np.ndarray:
    data = lmp.gather(name, 1, count)
    return np.ctypeslib.as_array(data, shape=(n * count,)).reshape(n, count).copy()


def _gather_int(lmp, name: str, n: int) -> np.ndarray:
    data = lmp.gather(name, 0, 1)
    return np.ctypeslib.as_array(data, shape=(n,)).copy()


def _wrapped(positions: np.ndarray, box_low, box_high) -> tuple[np.ndarray, tuple[float, float]]:
    """In-plane positions wrapped into [0, L_x) x [0, L_y), and (L_x, L_y)."""
    box = (box_high[0] - box_low[0], box_high[1] - box_low[1])
    return np.mod(positions[:, :2] - np.array(box_low[:2]), box), box


def read_positions(lmp) -> tuple[np.ndarray, tuple[float, float]]:
    """The disk centres (N, 2), wrapped into the cell and ordered by particle index, and
    the cell's sides (L_x, L_y): the cheap part of :func:`read_state`."""
    boxlo, boxhi = lmp.extract_box()[:2]
    return _wrapped(_gather(lmp, "x", 3, int(lmp.get_natoms())), boxlo, boxhi)


def read_state(lmp) -> DiskState:
    """The current state, gathered over ranks and ordered by particle index.

    Positions are wrapped into [0, L) (LAMMPS keeps owned atoms inside the cell)."""
    snapshot = take_snapshot(lmp)
    positions, box = _wrapped(snapshot.positions, snapshot.box_low, snapshot.box_high)
    return DiskState(
        positions=positions,
        radii=_gather(lmp, "radius", 1, int(lmp.get_natoms()))[:, 0],
        box=box,
        velocities=snapshot.velocities[:, :2],
        omegas=snapshot.omegas[:, 2],
        partners=snapshot.partners,
        tangential_displacement=snapshot.tangential_displacement,
    )


def read_forces(lmp) -> tuple[np.ndarray, np.ndarray]:
    """Net force (N, 2) and torque (N,) on every grain from the last force evaluation."""
    n = int(lmp.get_natoms())
    return _gather(lmp, "f", 3, n)[:, :2], _gather(lmp, "torque", 3, n)[:, 2]


def take_snapshot(lmp) -> Snapshot:
    """The exact current state (call between runs, when the history is in the atoms)."""
    n = int(lmp.get_natoms())
    boxlo, boxhi = lmp.extract_box()[:2]
    return Snapshot(positions=_gather(lmp, "x", 3, n), images=_gather_int(lmp, "image", n),
                    velocities=_gather(lmp, "v", 3, n), omegas=_gather(lmp, "omega", 3, n),
                    partners=_gather(lmp, f"d2_{PARTNER_ARRAY}", MAXCONTACT, n),
                    tangential_displacement=_gather(lmp, f"d2_{TANGENTIAL_ARRAY}", MAXCONTACT, n),
                    box_low=(boxlo[0], boxlo[1]), box_high=(boxhi[0], boxhi[1]))


def restore_snapshot(lmp, snapshot: Snapshot) -> None:
    """Put the system back bit for bit into the state of ``snapshot`` (same atoms)."""
    (xlo, ylo), (xhi, yhi) = snapshot.box_low, snapshot.box_high
    # first carry the grains to the snapshot's frame (the final relaxation may have
    # centred the cell since): an atom then lands on the rank that owns its restored
    # position, not a fraction of the cell away from it
    translate_cell(lmp, (0.5 * (xlo + xhi), 0.5 * (ylo + yhi)))
    command(lmp, f"change_box all x final {float(xlo)!r} {float(xhi)!r} y final {float(ylo)!r} {float(yhi)!r} units box")
    lmp.scatter("x", 1, 3, _double_array(snapshot.positions))
    lmp.scatter("image", 0, 1, _int_array(snapshot.images))
    lmp.scatter("v", 1, 3, _double_array(snapshot.velocities))
    lmp.scatter("omega", 1, 3, _double_array(snapshot.omegas))
    lmp.scatter(f"d2_{PARTNER_ARRAY}", 1, MAXCONTACT, _double_array(snapshot.partners))
    lmp.scatter(f"d2_{TANGENTIAL_ARRAY}", 1, MAXCONTACT, _double_array(snapshot.tangential_displacement))
