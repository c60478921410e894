"""The jamming protocol's progress (plain data, checkpointed as JSON after each accepted
cycle and each unsettled round of a final relaxation), and what is derived from it: the
packing result assembled at the end, and the time guide of the progress log."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .state import PackingResult, StageRecord, StructureSnapshot

FRICTIONLESS_JAMMING = 0.84  # phi_J of bidisperse disks (O'Hern et al. 2003): an upper bound for the progress line


@dataclass
class Progress:
    """The protocol's progress, checkpointed after each accepted cycle and each unsettled
    round of a final relaxation (JSON)."""

    cycle: int = 0
    md_steps: int = 0
    mu_now: float = 0.0
    timestep: float = 0.0
    log_strain: float = 0.0  # -ln(L / L_0) of the cell side
    # [log strain, P] of the accepted jammed relaxed states at the current mu, since the last unjamming
    jammed_points: list = field(default_factory=list)
    strain_cap: float = 0.0  # largest strain of the next stage: stage_strain, reduced by overshoots
    last_jammed: bool = False
    last_pressure: float = 0.0
    switched: bool = False
    jamming_packing_fraction: float | None = None
    switch_packing_fraction: float | None = None
    max_relaxed_pressure: float = 0.0
    wall_seconds: float = 0.0
    trace: list = field(default_factory=list)  # StageRecord rows as dicts
    # StructureSnapshot fields as dicts (positions flattened), one per fraction reached
    structure: list = field(default_factory=list)
    # engine.code_digest of each process that worked on the run, in order (a resume by other
    # code adds its own; "not recorded" for a part done before the digest existed)
    code_digests: list = field(default_factory=list)
    # the final relaxation in progress, if any: [time relaxed, exact residual] after each of its
    # unsettled rounds, and the monitor's residual target for its next round (so that a resume
    # goes on from its last round instead of starting it again); empty and 0 where none is
    final_rounds: list = field(default_factory=list)
    final_monitor_target: float = 0.0


def time_guide(log_strain: float, packing_fraction: float, elapsed: float) -> str:
    """Progress for long runs: the wall time the compression to phi = 0.84 (frictionless
    jamming; frictional packings stop lower) would take at the pace so far (``elapsed``
    seconds for ``log_strain`` done).  A guide, not a bound: the jammed phase and the
    final relaxation cost more per strain."""
    strain_left = 0.5 * math.log(FRICTIONLESS_JAMMING / packing_fraction) if packing_fraction > 0 else 0.0
    if log_strain <= 0 or strain_left <= 0:
        return "(to phi 0.84 at this pace: -) "
    return f"(to phi 0.84 at this pace: {elapsed * strain_left / log_strain:6.0f} s) "


def packing_result(static, progress: Progress, lammps_version: str, input_deck: str) -> PackingResult:
    """The packing of a protocol run: the static measurement of its final state
    (engine.final_state) with the run's counts, trace and saved structure."""
    return PackingResult(
        state=static.state, contacts=static.contacts, net_force=static.net_force,
        net_torque=static.net_torque, pressure=static.pressure, packing_fraction=static.packing_fraction,
        max_force_residual=static.max_force_residual, max_torque_residual=static.max_torque_residual,
        cycles=progress.cycle, steps=progress.md_steps, wall_seconds=progress.wall_seconds,
        lammps_version=lammps_version,
        trace=[StageRecord(**row) for row in progress.trace],
        jamming_packing_fraction=float(progress.jamming_packing_fraction
                                       if progress.jamming_packing_fraction is not None else static.packing_fraction),
        max_relaxed_pressure=float(progress.max_relaxed_pressure),
        switch_packing_fraction=(float(progress.switch_packing_fraction)
                                 if progress.switch_packing_fraction is not None else float("nan")),
        input_deck=input_deck, code_digests=list(progress.code_digests),
        structure=[StructureSnapshot(**(row | {"box": tuple(row["box"]),
                                               "positions": np.asarray(row["positions"]).reshape(-1, 2)}))
                   for row in progress.structure],
    )
