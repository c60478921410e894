"""Compile the hertz/mindlin/2d pair-style plugin against the installed LAMMPS wheel.

The plugin must match the LAMMPS version and the MPI library it is loaded into, so
it is compiled here, with the virtual environment's MPICH compiler wrapper
(``mpicxx``) and the wheel's own headers, and cached under a name that hashes the
sources, the LAMMPS version and the compiler.  Nothing prebuilt is committed.

Run ``python -m engine.build_plugin`` to build it ahead of time (the set-up does);
:func:`plugin_path` builds it on first use otherwise.
"""

from __future__ import annotations

import datetime
import hashlib
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

SOURCE_DIR = Path(__file__).resolve().parent / "plugin"
PLUGIN_SOURCES = ("pair_hertz_mindlin_2d.cpp", "plugin_init.cpp")


def plugin_headers(source_dir: Path = SOURCE_DIR) -> tuple[str, ...]:
    """Every header of the plugin's folder, by name: one added later is part of the build's
    and the workflow's hash."""
    return tuple(sorted(path.name for path in source_dir.glob("*.h")))


PLUGIN_HEADERS = plugin_headers()
BUILD_DIR = SOURCE_DIR / "build"


class PluginBuildError(RuntimeError):
    """The plugin could not be compiled; the message carries the compiler output."""


def lammps_package_dir() -> Path:
    """Directory of the installed ``lammps`` Python package (holds headers and liblammps)."""
    import importlib.util

    spec = importlib.util.find_spec("lammps")
    if spec is None or spec.origin is None:
        raise PluginBuildError("the 'lammps' package is not installed; run the set-up (see README)")
    return Path(spec.origin).resolve().parent


def lammps_version_string(version_number: int) -> str:
    """LAMMPS version string (``LAMMPS_VERSION``, e.g. '22 Jul 2025') from its number 20250722."""
    date = datetime.date(version_number // 10000, version_number // 100 % 100, version_number % 100)
    return f"{date.day} {date.strftime('%b')} {date.year}"


def installed_lammps_version() -> int:
    """Version number of the installed LAMMPS wheel, read from its package metadata."""
    from importlib.metadata import version

    major, month, day = version("lammps").split(".")[:3]
    return int(major) * 10000 + int(month) * 100 + int(day)


def mpi_compiler() -> Path:
    """The MPICH C++ compiler wrapper of this environment (brought by the ``mpich`` wheel)."""
    candidate = Path(sys.prefix) / "bin" / "mpicxx"
    if candidate.exists():
        return candidate
    found = shutil.which("mpicxx")
    if found is None:
        raise PluginBuildError("no mpicxx found; install 'lammps[mpi]' into this environment")
    return Path(found)


def source_digest(source_dir: Path = SOURCE_DIR) -> str:
    """Hash of the plugin's C++ sources in ``source_dir`` (the sources and every header): a
    workflow parameter of every packing, so that editing the contact law reruns the
    packings it made."""
    digest = hashlib.sha256()
    for name in PLUGIN_SOURCES + plugin_headers(source_dir):
        digest.update((source_dir / name).read_bytes())
    return digest.hexdigest()[:16]


def _fingerprint(compiler: Path, version_number: int) -> str:
    digest = hashlib.sha256(source_digest().encode())
    digest.update(str(compiler).encode())
    digest.update(str(version_number).encode())
    return digest.hexdigest()[:16]


def plugin_path(rebuild: bool = False) -> Path:
    """Path of the compiled plugin, compiling it first if it is missing or stale."""
    compiler = mpi_compiler()
    version_number = installed_lammps_version()
    target = BUILD_DIR / f"hertz_mindlin_2d-{_fingerprint(compiler, version_number)}.so"
    if target.exists() and not rebuild:
        return target
    include = lammps_package_dir() / "include" / "lammps"
    BUILD_DIR.mkdir(parents=True, exist_ok=True)
    version = lammps_version_string(version_number)
    # Compile to a temporary name in the same folder, then rename: a concurrent job
    # never loads a half-written library.
    fd, tmp = tempfile.mkstemp(suffix=".so", dir=BUILD_DIR)
    os.close(fd)
    cmd = [
        str(compiler), "-O3", "-fPIC", "-shared", "-std=c++17", "-DLAMMPS_SMALLBIG",
        f'-DHM2D_LAMMPS_VERSION="{version}"', f"-I{include}",
        *[str(SOURCE_DIR / s) for s in PLUGIN_SOURCES], "-o", tmp,
    ]
    result = subprocess.run(cmd, capture_output=True, text=True)
    if result.returncode != 0:
        os.unlink(tmp)
        raise PluginBuildError(f"compiling the plugin failed:\n{' '.join(cmd)}\n{result.stderr}")
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o755 & ~umask)  # mkstemp's 0600 would keep the library from others on shared storage
    os.replace(tmp, target)
    for stale in BUILD_DIR.glob("hertz_mindlin_2d-*.so"):
        if stale != target:
            stale.unlink(missing_ok=True)
    return target


def main() -> None:
    print(plugin_path(rebuild="--rebuild" in sys.argv))


if __name__ == "__main__":
    main()
