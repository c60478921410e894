"""Plain data of the engine, below the LAMMPS layer: disk states, the protocol's stage
records, and the final packing.  NumPy only; every other engine module may import it.

Units are the study's (``config/engine.yaml``): disk mass 1, lengths as the radii,
time in the unit that goes with k_n' = 2e6 (paper Sec. II).
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields

import numpy as np

from .contact_law import Contacts
from .plugin_abi import MAXCONTACT

# the code digest (engine.code_digest) of a packing, or a part of its run, made before
# digests existed; here, in the plain data, because formats and analysis read it too
UNRECORDED = "not recorded"


@dataclass(frozen=True)
class StabilityChecks:
    """Run-time checks done by the plugin (config ``engine``: steps_per_collision, ...)."""

    steps_per_collision: float  # minimum MD steps per Hertz collision at the current overlaps
    max_overlap: float  # largest overlap / smaller radius before the run is declared blown up
    check_every: int  # MD steps between the (MPI-reduced) checks


@dataclass
class DiskState:
    """Positions, velocities and contact histories of N disks in a periodic box."""

    positions: np.ndarray  # (N, 2) [length]
    radii: np.ndarray  # (N,) [length]
    box: tuple[float, float]  # (L_x, L_y) [length], cell [0, L_x) x [0, L_y)
    velocities: np.ndarray = field(default=None)  # (N, 2) [length/time]
    omegas: np.ndarray = field(default=None)  # (N,) [1/time]
    partners: np.ndarray = field(default=None)  # (N, MAXCONTACT) partner tags, 0 = empty
    tangential_displacement: np.ndarray = field(default=None)  # (N, MAXCONTACT) Delta^(t), Eq. (rotation)

    def __post_init__(self) -> None:
        n = len(self.radii)
        if self.velocities is None:
            self.velocities = np.zeros((n, 2))
        if self.omegas is None:
            self.omegas = np.zeros(n)
        if self.partners is None:
            self.partners = np.zeros((n, MAXCONTACT))
        if self.tangential_displacement is None:
            self.tangential_displacement = np.zeros((n, MAXCONTACT))

    @property
    def n_particles(self) -> int:
        return len(self.radii)

    def pair_tangential_displacement(self, pairs: np.ndarray) -> np.ndarray:
        """Delta^(t) stored for each pair (i, j) of ``pairs`` (0 where none is stored)."""
        out = np.zeros(len(pairs))
        for c, (i, j) in enumerate(pairs):
            hit = np.nonzero(self.partners[i] == j + 1)[0]
            if hit.size:
                out[c] = self.tangential_displacement[i, hit[0]]
        return out


@dataclass(frozen=True)
class Snapshot:
    """Everything that determines the dynamics from here on, bit for bit: a rollback
    restores it exactly (the protocol's return to the state before a stage)."""

    positions: np.ndarray  # (N, 3) unwrapped as LAMMPS holds them
    images: np.ndarray  # (N,) LAMMPS image flags
    velocities: np.ndarray  # (N, 3)
    omegas: np.ndarray  # (N, 3)
    partners: np.ndarray  # (N, MAXCONTACT)
    tangential_displacement: np.ndarray  # (N, MAXCONTACT)
    box_low: tuple[float, float]
    box_high: tuple[float, float]


STAGE_KINDS = ("compress", "relax", "final", "rollback", "switch")


@dataclass
class StageRecord:
    """One row of the protocol trace (the packing file's ``stage`` dimension)."""

    cycle: int  # compression cycle the stage belongs to
    kind: str  # one of STAGE_KINDS
    strain: float  # strain increment of a compression stage (-ln of the side's factor), else 0
    log_strain: float  # -ln(L / L_0) of the cell side after the stage
    packing_fraction: float
    pressure: float  # virial pressure [force/length]
    contacts: float
    sliding: float  # contacts at the Coulomb limit
    max_speed: float  # max_i max(|v_i|, |w_i| R_i) [length/time]
    mu: float  # friction coefficient in force during the stage
    md_steps: int  # MD steps of the stage
    timestep: float  # [time] last timestep of the stage
    residual: float  # max |F_i| / estimated mean contact force at its end

    @classmethod
    def columns(cls) -> list[str]:
        return [f.name for f in fields(cls)]


@dataclass(frozen=True)
class StructureSnapshot:
    """The disk centres at one packing fraction along the compression (a kept relaxed
    state), for the structure factor of the dilute phase (paper Sec. IV.D)."""

    target_packing_fraction: float  # the requested fraction (engine.structure_packing_fractions)
    packing_fraction: float  # of the state saved: the first kept one at or above the target
    pressure: float  # virial pressure [force/length]
    mu: float  # friction coefficient in force when it was reached
    log_strain: float  # -ln(L / L_0) of the cell side
    box: tuple[float, float]  # (L_x, L_y) [length]
    positions: np.ndarray  # (N, 2) [length], wrapped into the cell, by particle index


@dataclass
class PackingResult:
    """A final packing in mechanical equilibrium and everything the packing file stores."""

    state: DiskState
    contacts: Contacts
    net_force: np.ndarray  # (N, 2) [force], LAMMPS's sum of contact forces: the residual
    net_torque: np.ndarray  # (N,) [force length]
    pressure: float  # virial pressure (1/2A) sum F.r [force/length]
    packing_fraction: float
    max_force_residual: float  # max_i |F_i| / mean_c |F_ij|
    max_torque_residual: float  # max_i |tau_i| / mean_c |tau_ij|
    cycles: int
    steps: int
    wall_seconds: float
    lammps_version: str
    trace: list[StageRecord]
    jamming_packing_fraction: float  # phi of the first jammed relaxed state
    max_relaxed_pressure: float  # largest P of a relaxed state kept on the way (compression only)
    switch_packing_fraction: float = float("nan")  # friction_switch: phi where mu was restored
    input_deck: str = ""  # the LAMMPS commands that defined the system (lammps_system.input_deck)
    structure: list[StructureSnapshot] = field(default_factory=list)  # along the compression
    code_digests: list[str] = field(default_factory=list)  # engine code of the processes that made it (progress)
