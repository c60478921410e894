"""The study's tables, text and figures: CSV read back by :func:`read_csv`; every write
goes to a temporary name in its folder and is renamed when complete, so that an
interrupted job leaves no half-written file.  (netCDF files: :func:`formats.netcdf.write_atomically`.)"""

from __future__ import annotations

import csv
import os
from pathlib import Path

from .netcdf import temporary_beside as _temporary_beside


def read_csv(path: Path) -> list[dict[str, str]]:
    """The rows of a CSV table with a header row, each a dict of strings by column."""
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))


def write_csv(rows: list[dict], columns: list[str], out: Path) -> None:
    """A CSV table with a header row; missing entries are left empty."""
    out = Path(out)
    tmp = _temporary_beside(out)
    with open(tmp, "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=columns, restval="")
        writer.writeheader()
        writer.writerows(rows)
    os.replace(tmp, out)


def write_text(lines: list[str], out: Path) -> None:
    """A text file (markdown, JSON) from its lines."""
    out = Path(out)
    tmp = _temporary_beside(out)
    tmp.write_text("\n".join(lines) + "\n")
    os.replace(tmp, out)


def save_figure(fig, stem: Path, formats: tuple[str, ...] = ("pdf", "png"), dpi: int = 200) -> None:
    """``stem``.pdf and ``stem``.png from a matplotlib figure, which is then closed.  The
    PDF carries no creation date, so a figure redrawn from the same data is the same file
    (a committed figure changes only where its content does)."""
    import matplotlib.pyplot as plt

    stem = Path(stem)
    for ext in formats:
        tmp = _temporary_beside(stem, suffix=f".{ext}")
        fig.savefig(tmp, dpi=dpi, format=ext, metadata={"CreationDate": None} if ext == "pdf" else None)
        os.replace(tmp, stem.with_suffix(f".{ext}"))
    plt.close(fig)
