"""Which engine code made a packing: a digest of the engine's Python modules and the
contact-law plugin's C++ sources, written into every packing file (attribute
``engine_code_digest``).

Two packings with one digest were made by the same code; a set whose members carry
different digests mixes engines (analysis.summary's packings table shows each packing's).
The engine settings are recorded beside it, one attribute each (``engine_<key>``), so the
defaults file config/engine.yaml is not part of the code.  Any edit, a comment too,
changes the digest: it says *same code*, not *same physics*.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent
CODE_SUFFIXES = (".py", ".cpp", ".h")


def code_files(package: Path = PACKAGE) -> list[Path]:
    """The engine's code files under ``package``, in a fixed order (build products excluded)."""
    return sorted(path for path in package.rglob("*")
                  if path.is_file() and path.suffix in CODE_SUFFIXES
                  and not {"__pycache__", "build"} & set(path.relative_to(package).parts))


def engine_code_digest(package: Path = PACKAGE) -> str:
    """16 hex digits of the sha256 over each code file's relative path and bytes."""
    digest = hashlib.sha256()
    for path in code_files(package):
        digest.update(path.relative_to(package).as_posix().encode() + b"\0")
        digest.update(path.read_bytes() + b"\0")
    return digest.hexdigest()[:16]
