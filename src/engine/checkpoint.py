"""Checkpoints of the jamming protocol: a LAMMPS restart file, a JSON file of the
protocol's progress, and the snapshot of the state before the last stage (so that a
resumed run can still undo that stage), written together after each accepted cycle
and after each unsettled round of a final relaxation.

Each write is a new generation: the restart and the snapshot go under names of their own
(``state-<g>.restart``, ``before_stage-<g>.npz``), then the progress file, which names
them, is renamed into place, and only then are the earlier generation's files removed.
A run stopped at any moment therefore leaves a whole checkpoint, the new one or the one
before.  (Checkpoints of earlier code, with the fixed names ``state.restart`` and
``before_stage.npz`` and no names in the progress, are still read.)  A run resumes a
checkpoint only if it was written for the same parameters (the fingerprint)."""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from dataclasses import fields
from pathlib import Path

import numpy as np

from .lammps_system import write_restart
from .params import without_neutral_later
from .progress import Progress
from .state import Snapshot


def run_fingerprint(params, n_particles: int, seed: int, start=None) -> str:
    """Hash of everything that determines a packing (engine parameters, N, seed, and the
    start state if one is given): a checkpoint is only resumed by the run it was written for."""
    # a parameter added since, at the value that does what the engine did before it, is left
    # out: a checkpoint written before it existed is resumed by the same run
    values = without_neutral_later(params.as_dict())
    text = json.dumps({"params": values, "n": n_particles, "seed": seed}, sort_keys=True)
    digest = hashlib.sha256(text.encode())
    if start is not None:
        digest.update(np.ascontiguousarray(start.positions).tobytes())
        digest.update(np.ascontiguousarray(start.radii).tobytes())
    return digest.hexdigest()[:16]


class CheckpointError(RuntimeError):
    """A checkpoint exists but belongs to another run."""


class Checkpoint:
    """The checkpoint folder of one packing."""

    def __init__(self, folder: Path, fingerprint: str, rank: int):
        self.folder = Path(folder)
        self.fingerprint = fingerprint
        self.rank = rank
        self.progress_file = self.folder / "protocol.json"
        # the files of the checkpoint in the folder, named by its progress file (load, write);
        # before either, those of earlier code's fixed names
        self.restart_file = self.folder / "state.restart"
        self.before_stage_file: Path | None = self.folder / "before_stage.npz"
        self.generation = 0  # of the last checkpoint read or written (every rank counts alike)

    def load(self) -> tuple[dict, tuple[Snapshot, dict] | None] | None:
        """The saved progress and the state before its last stage (or None), or None where
        there is no checkpoint."""
        if not self.progress_file.exists():
            return None
        saved = json.loads(self.progress_file.read_text())
        named = saved.get("files")
        if named is None and not self.restart_file.exists():
            return None  # earlier code's checkpoint, never whole
        if saved.get("fingerprint") != self.fingerprint:
            raise CheckpointError(f"checkpoint in {self.folder} was written for other parameters; "
                                  "remove it to start again")
        unknown = sorted(set(saved["progress"]) - {f.name for f in fields(Progress)})
        if unknown:  # written by newer engine code, whose progress this code cannot carry on
            raise CheckpointError(f"checkpoint in {self.folder} records progress this engine code does not know "
                                  f"({', '.join(unknown)}): it was written by newer code; resume it with that code, "
                                  "or remove it to start again")
        if named is not None:
            self.generation = int(saved["generation"])
            self.restart_file = self.folder / named["restart"]
            self.before_stage_file = self.folder / named["before_stage"] if named["before_stage"] else None
            missing = [path.name for path in (self.restart_file, self.before_stage_file)
                       if path is not None and not path.exists()]
            if missing:
                raise CheckpointError(f"checkpoint in {self.folder} names {', '.join(missing)}, which is missing; "
                                      "remove the folder to start again")
        before = None
        if saved.get("before_stage") and self.before_stage_file is not None and self.before_stage_file.exists():
            with np.load(self.before_stage_file) as arrays:
                snapshot = Snapshot(**{f.name: arrays[f.name] for f in fields(Snapshot) if not f.name.startswith("box")},
                                    box_low=tuple(map(float, arrays["box_low"])),
                                    box_high=tuple(map(float, arrays["box_high"])))
            before = (snapshot, saved["before_stage"])
        return saved["progress"], before

    def write(self, lmp, progress: dict, before_stage: tuple[Snapshot, dict] | None = None) -> None:
        """Write the LAMMPS state (all ranks), ``progress`` and ``before_stage`` (rank 0), as
        the next generation."""
        self.generation += 1
        restart = self.folder / f"state-{self.generation}.restart"
        snapshot = self.folder / f"before_stage-{self.generation}.npz" if before_stage is not None else None
        if self.rank == 0:
            self.folder.mkdir(parents=True, exist_ok=True)
        tmp_restart = restart.with_name(restart.name + ".tmp")
        write_restart(lmp, tmp_restart)
        if self.rank == 0:
            os.replace(tmp_restart, restart)
            if before_stage is not None:
                tmp_npz = snapshot.with_name(f"{snapshot.stem}.tmp.npz")
                np.savez(tmp_npz, **{f.name: np.asarray(getattr(before_stage[0], f.name)) for f in fields(Snapshot)})
                os.replace(tmp_npz, snapshot)
            tmp = self.progress_file.with_name(self.progress_file.name + ".tmp")
            tmp.write_text(json.dumps({"fingerprint": self.fingerprint, "progress": progress,
                                       "before_stage": before_stage[1] if before_stage is not None else None,
                                       "generation": self.generation,
                                       "files": {"restart": restart.name,
                                                 "before_stage": snapshot.name if snapshot is not None else None}}))
            os.replace(tmp, self.progress_file)  # from here on, the checkpoint is this generation
            self._remove_all_but(restart, snapshot)
        self.restart_file, self.before_stage_file = restart, snapshot

    def _remove_all_but(self, *kept: Path | None) -> None:
        """Remove the restart and snapshot files of every other generation (and earlier code's)."""
        names = {path.name for path in kept if path is not None}
        for pattern in ("state*.restart", "before_stage*.npz"):
            for path in self.folder.glob(pattern):
                if path.name not in names:
                    path.unlink(missing_ok=True)

    def remove(self) -> None:
        if self.rank == 0:
            shutil.rmtree(self.folder, ignore_errors=True)
