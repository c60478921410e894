"""Atomic file writes shared by every writer of the study (packings, spectra, ensembles,
tables, figures): write to a temporary name in the destination folder, then rename, so
that a reader or a resumed workflow never sees a half-written file.  The temporary file
gets the permissions an ordinary new file would (0666 minus the umask), not mkstemp's
0600, so results on shared storage are readable by others."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def temporary_beside(out: Path, suffix: str = ".tmp") -> Path:
    """An empty temporary file next to ``out`` (its folder created), mode 0666 & ~umask."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{out.name}.", suffix=suffix, dir=out.parent)
    os.close(fd)
    os.chmod(tmp, 0o666 & ~_umask())
    return Path(tmp)
