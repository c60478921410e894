"""Build a 2D periodic disk system in LAMMPS and read its state back.

Particles are LAMMPS atoms with tag = index + 1; every array here is ordered by
particle index, gathered over all MPI ranks.  One atom type per distinct radius
(types only carry the radius; all disks have mass 1).
"""

from __future__ import annotations

import ctypes
from dataclasses import dataclass, field

import numpy as np

from .contact_law import LawParameters

HISTORY_FIX = "HM2D_HISTORY"  # the fix ID the plugin looks for (pair_hertz_mindlin_2d.cpp)
MAXCONTACT = 16  # PairHertzMindlin2D::MAXCONTACT
# internal variable where the plugin stores the Hertz collision time at each stability check passed
COLLISION_TIME_VARIABLE = "hm2d_collision_time"
# what LAMMPS or the plugin says when the dynamics blew up (too large a timestep)
BLOW_UP_CAUSES = ("Lost atoms", "runaway overlap", "non-finite contact force")


@dataclass(frozen=True)
class StabilityChecks:
    """Run-time checks done by the plugin (config ``engine.stability``)."""

    steps_per_collision: float  # minimum MD steps per Hertz collision at the current overlaps
    max_overlap: float  # largest overlap / smaller radius before the run is declared blown up
    check_every: int  # MD steps between the (MPI-reduced) checks


@dataclass
class DiskState:
    """Positions, velocities and contact histories of N disks in a periodic box."""

    positions: np.ndarray  # (N, 2)
    radii: np.ndarray  # (N,)
    box: tuple[float, float]  # (L_x, L_y), cell [0, L_x) x [0, L_y)
    velocities: np.ndarray = field(default=None)  # (N, 2)
    omegas: np.ndarray = field(default=None)  # (N,)
    partners: np.ndarray = field(default=None)  # (N, MAXCONTACT) partner tags, 0 = empty
    shear: np.ndarray = field(default=None)  # (N, MAXCONTACT) Delta^(t) of each partner

    def __post_init__(self) -> None:
        n = len(self.radii)
        if self.velocities is None:
            self.velocities = np.zeros((n, 2))
        if self.omegas is None:
            self.omegas = np.zeros(n)
        if self.partners is None:
            self.partners = np.zeros((n, MAXCONTACT))
        if self.shear is None:
            self.shear = np.zeros((n, MAXCONTACT))

    @property
    def n_particles(self) -> int:
        return len(self.radii)

    def pair_shear(self, pairs: np.ndarray) -> np.ndarray:
        """Delta^(t) stored for each pair (i, j) of ``pairs`` (0 where none is stored)."""
        out = np.zeros(len(pairs))
        for c, (i, j) in enumerate(pairs):
            hit = np.nonzero(self.partners[i] == j + 1)[0]
            if hit.size:
                out[c] = self.shear[i, hit[0]]
        return out


def pair_style_command(law: LawParameters, checks: StabilityChecks) -> str:
    """The ``pair_style hertz/mindlin/2d`` command for these parameters."""
    return (
        f"pair_style hertz/mindlin/2d kn {float(law.kn)!r} kt {float(law.kt)!r} gamma_n {float(law.gamma_n)!r} "
        f"gamma_t {float(law.gamma_t)!r} mu {float(law.mu)!r} model {law.model} cap {law.cap} "
        f"steps_per_collision {float(checks.steps_per_collision)!r} max_overlap {float(checks.max_overlap)!r} "
        f"check_every {int(checks.check_every)}"
    )


def _double_array(values: np.ndarray):
    flat = np.ascontiguousarray(values, dtype=float).ravel()
    return (ctypes.c_double * flat.size)(*flat)


def create_system(lmp, state: DiskState, law: LawParameters, checks: StabilityChecks, timestep: float,
                  integrate_rotation: bool = True) -> None:
    """Define box, disks (mass 1, moment of inertia m R^2/2), contact law and integrator."""
    lx, ly = state.box
    radii_types = np.unique(state.radii)
    types = np.searchsorted(radii_types, state.radii) + 1
    n = state.n_particles
    for command in (
        "units lj",
        "dimension 2",
        "atom_style sphere",
        "atom_modify map array",
        "boundary p p p",
        "newton off",  # the plugin updates the history of the grains each rank owns
        "comm_modify vel yes",  # the history needs the velocities of ghost grains
        f"region cell block 0 {float(lx)!r} 0 {float(ly)!r} -0.5 0.5",
        f"create_box {len(radii_types)} cell",
        f"fix {HISTORY_FIX} all property/atom d2_hm2d_partner {MAXCONTACT} d2_hm2d_shear {MAXCONTACT} ghost no",
    ):
        lmp.command(command)
    positions = np.zeros((n, 3))
    positions[:, :2] = np.mod(state.positions, state.box)
    lmp.create_atoms(n, list(range(1, n + 1)), [int(t) for t in types], positions.ravel().tolist())
    for t, radius in enumerate(radii_types, start=1):
        lmp.command(f"set type {t} diameter {float(2.0 * radius)!r}")
    lmp.command("set type * mass 1.0")
    write_dynamic_state(lmp, state)
    define_dynamics(lmp, law, checks, timestep, integrate_rotation)


def define_dynamics(lmp, law: LawParameters, checks: StabilityChecks, timestep: float,
                    integrate_rotation: bool = True) -> None:
    """Contact law, neighbour lists, integrator and the computes the driver reads."""
    lmp.command(pair_style_command(law, checks))
    lmp.command("pair_coeff * *")
    lmp.command("neighbor 0.1 bin")  # skin [length]: a tenth of the small diameter's scale
    lmp.command("neigh_modify delay 0 every 1 check yes")
    # nve/sphere with 'disc': moment of inertia m R^2 / 2; nve alone freezes rotation
    lmp.command("fix integrate all nve/sphere disc" if integrate_rotation else "fix integrate all nve")
    lmp.command("fix planar all enforce2d")
    lmp.command(f"timestep {float(timestep)!r}")
    lmp.command("compute contacts all pair hertz/mindlin/2d")
    lmp.command("compute virial_pressure all pressure NULL virial")
    lmp.command(f"variable {COLLISION_TIME_VARIABLE} internal 0.0")


class BlowUpError(RuntimeError):
    """The dynamics blew up; the message names the cause and a safe timestep."""


def is_timestep_failure(error: Exception) -> bool:
    """A blow-up or the plugin's timestep refusal: resuming the run would fail again."""
    return isinstance(error, BlowUpError) or "timestep too large" in str(error)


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
    lmp.command(f"read_restart {restart_file}")
    lmp.command(f"fix {HISTORY_FIX} all property/atom d2_hm2d_partner {MAXCONTACT} d2_hm2d_shear {MAXCONTACT} ghost no")
    lmp.command("newton off")
    lmp.command("comm_modify vel yes")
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
    lmp.scatter("d2_hm2d_partner", 1, MAXCONTACT, _double_array(state.partners))
    lmp.scatter("d2_hm2d_shear", 1, MAXCONTACT, _double_array(state.shear))


def _gather(lmp, name: str, count: int, n: int) -> np.ndarray:
    data = lmp.gather(name, 1, count)
    return np.ctypeslib.as_array(data, shape=(n * count,)).reshape(n, count).copy()


def box_lengths(lmp) -> tuple[float, float]:
    boxlo, boxhi = lmp.extract_box()[:2]
    return (boxhi[0] - boxlo[0], boxhi[1] - boxlo[1])


def read_state(lmp) -> DiskState:
    """The current state, gathered over ranks and ordered by particle index.

    Positions are wrapped into [0, L) (LAMMPS keeps owned atoms inside the cell)."""
    n = int(lmp.get_natoms())
    boxlo = lmp.extract_box()[0]
    x = _gather(lmp, "x", 3, n)
    box = box_lengths(lmp)
    positions = np.mod(x[:, :2] - np.asarray(boxlo[:2]), box)
    return DiskState(
        positions=positions,
        radii=_gather(lmp, "radius", 1, n)[:, 0],
        box=box,
        velocities=_gather(lmp, "v", 3, n)[:, :2],
        omegas=_gather(lmp, "omega", 3, n)[:, 2],
        partners=_gather(lmp, "d2_hm2d_partner", MAXCONTACT, n),
        shear=_gather(lmp, "d2_hm2d_shear", MAXCONTACT, n),
    )


def read_forces(lmp) -> tuple[np.ndarray, np.ndarray]:
    """Net force (N, 2) and torque (N,) on every grain from the last force evaluation."""
    n = int(lmp.get_natoms())
    return _gather(lmp, "f", 3, n)[:, :2], _gather(lmp, "torque", 3, n)[:, 2]
