"""Start LAMMPS from the PyPI wheel with the contact-law plugin loaded.

The wheel's ``liblammps.so`` links against MPICH's ``libmpi.so.12``, which lies in
the virtual environment's ``lib/`` and is not on the loader path; it is loaded
first with global symbol visibility (``../shared/notes/lammps-wheel.md``).
"""

from __future__ import annotations

import ctypes
import sys
from pathlib import Path

from .build_plugin import plugin_path

_MPI_LOADED = False
_PLUGIN_LOADED = False  # plugins are global to the process: later instances inherit them


def load_mpi() -> None:
    """Make MPICH's shared library visible to ``liblammps.so`` (idempotent)."""
    global _MPI_LOADED
    if _MPI_LOADED:
        return
    for prefix in (Path(sys.prefix), Path(sys.base_prefix)):
        candidate = prefix / "lib" / "libmpi.so.12"
        if candidate.exists():
            ctypes.CDLL(str(candidate), mode=ctypes.RTLD_GLOBAL)
            break
    else:  # fall back on the system loader path
        ctypes.CDLL("libmpi.so.12", mode=ctypes.RTLD_GLOBAL)
    _MPI_LOADED = True


def start_lammps(log: str | None = None, screen: bool = False, comm=None):
    """A ``lammps.lammps`` instance with ``pair_style hertz/mindlin/2d`` available.

    ``comm`` is an optional mpi4py communicator; without it LAMMPS runs on
    ``MPI_COMM_WORLD`` (all ranks started by ``mpiexec``).
    """
    load_mpi()
    import lammps

    args = ["-nocite", "-log", log or "none"]
    if not screen:
        args += ["-screen", "none"]
    lmp = lammps.lammps(cmdargs=args, comm=comm) if comm is not None else lammps.lammps(cmdargs=args)
    global _PLUGIN_LOADED
    if not _PLUGIN_LOADED:
        lmp.command(f"plugin load {plugin_path()}")
        _PLUGIN_LOADED = True
    return lmp

