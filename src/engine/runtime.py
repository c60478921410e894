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

_MPI_LIBRARY: ctypes.CDLL | None = None
_PLUGIN_LOADED = False  # plugins are global to the process: later instances inherit them


def load_mpi() -> None:
    """Make MPICH's shared library visible to ``liblammps.so`` (idempotent)."""
    global _MPI_LIBRARY
    if _MPI_LIBRARY is not None:
        return
    for prefix in (Path(sys.prefix), Path(sys.base_prefix)):
        candidate = prefix / "lib" / "libmpi.so.12"
        if candidate.exists():
            _MPI_LIBRARY = ctypes.CDLL(str(candidate), mode=ctypes.RTLD_GLOBAL)
            break
    else:  # fall back on the system loader path
        _MPI_LIBRARY = ctypes.CDLL("libmpi.so.12", mode=ctypes.RTLD_GLOBAL)


def finalize_mpi() -> None:
    """End MPI on this rank (``MPI_Finalize``) once every LAMMPS instance is closed; call it
    last, just before a program run under ``mpiexec`` exits *successfully*.

    Why: MPICH's launcher kills the other ranks of a world as soon as one rank exits without
    having finalized. A rank with nothing left to do would then kill rank 0 while it writes
    the output file, and mpiexec would still exit 0 (seen with the wheel's MPICH 5.0). A rank
    that has finalized no longer sets off that cleanup when it exits. A failing rank must
    not call it (the others may be waiting for it in a collective): it calls
    ``abort_mpi_world``. Nothing is done where MPI was never started or is
    already finalized; no LAMMPS instance can be made in this process afterwards.
    """
    if mpi_running():
        _MPI_LIBRARY.MPI_Finalize()


# MPICH's handle of MPI_COMM_WORLD (mpi.h: #define MPI_COMM_WORLD ((MPI_Comm)0x44000000)); the
# wheel's LAMMPS is built against MPICH, whose ABI this is
_MPICH_COMM_WORLD = ctypes.c_int(0x44000000)


def mpi_running() -> bool:
    """Whether this process has started MPI and not yet finalized it."""
    if _MPI_LIBRARY is None:
        return False
    started, finished = ctypes.c_int(0), ctypes.c_int(0)
    _MPI_LIBRARY.MPI_Initialized(ctypes.byref(started))
    _MPI_LIBRARY.MPI_Finalized(ctypes.byref(finished))
    return bool(started.value) and not finished.value


def abort_mpi_world(status: int) -> None:
    """End every rank of a run on several MPI ranks (``MPI_Abort`` on MPI_COMM_WORLD, with
    ``status``) from a rank that failed; nothing on one rank or where MPI is not running.

    Why: the other ranks may be waiting for this one in a collective. MPICH's mpiexec kills
    them when a rank exits unfinalized, but srun by default does not, and they would wait
    until the job's time limit.
    """
    if not mpi_running():
        return
    size = ctypes.c_int(1)
    _MPI_LIBRARY.MPI_Comm_size(_MPICH_COMM_WORLD, ctypes.byref(size))
    if size.value > 1:
        sys.stdout.flush()
        sys.stderr.flush()  # the error line first: MPI_Abort does not return
        _MPI_LIBRARY.MPI_Abort(_MPICH_COMM_WORLD, ctypes.c_int(status))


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



# Memory of a run, measured by benchmarks/large_n.py (dilute start, one rank): ~130 MB for
# LAMMPS and Python, then 1.4 kB per disk at N = 1e6.  Dense packings hold about twice
# the neighbours, so the estimate doubles the per-disk part.
BASE_MEMORY_BYTES = 130e6
MEMORY_PER_DISK_BYTES = 3.0e3


def meminfo_bytes(field: str) -> float | None:
    """A field of /proc/meminfo ("MemTotal", "MemAvailable") in bytes, or None where there
    is none (not Linux)."""
    try:
        for line in Path("/proc/meminfo").read_text().splitlines():
            if line.startswith(f"{field}:"):
                return float(line.split()[1]) * 1024.0
    except OSError:
        return None
    return None


def refuse_if_too_large(n_particles: int, available: float | None = None) -> None:
    """Refuse, before anything is allocated, a system this machine's memory cannot hold."""
    available = meminfo_bytes("MemAvailable") if available is None else available
    needed = BASE_MEMORY_BYTES + MEMORY_PER_DISK_BYTES * n_particles
    if available is not None and needed > available:
        largest = int((available - BASE_MEMORY_BYTES) / MEMORY_PER_DISK_BYTES)
        raise MemoryError(f"N = {n_particles} disks need about {needed / 1e9:.3g} GB but {available / 1e9:.3g} GB "
                          f"are available; this machine holds up to about N = {largest:.3g} "
                          "on one rank (several machines with MPI hold more)")
