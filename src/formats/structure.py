"""The structure file: the density structure factor and the near-contact spectrum of the
disk centres saved along the compression (packing file, `structure` dimension), for the
packings of one condition and size (docs/analysis-files.md), written by
``python -m analysis.structure``.  A state a packing did not reach is NaN in it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from .layout import check_layout, laid_out
from .netcdf import read_netcdf

_SSS, _SS = ("seed", "state", "shell"), ("seed", "state")

VARIABLES = {
    "S_density": (_SSS, "1", "density structure factor S(k), shell average"),
    "S_neighbours": (_SSS, "1", "near-contact-number fluctuation spectrum |sum_j (z_j - <z>) e^{-ik.r_j}|^2 / N, "
                     "shell average"),
    "mean_neighbours": (_SS, "1", "mean near-contact number <z> (gap below near_contact_gap (R_i + R_j))"),
    "touching_fraction": (_SS, "1", "fraction of disks with at least one near contact"),
    "packing_fraction": (_SS, "1", "packing fraction"),
    "pressure": (_SS, "force/length", "virial pressure"),
    "box_length": (_SS, "length", "cell side"),
}
COORDINATES = {
    "seed": (("seed",), None, "seed of the packing (the same seed pairs packings across conditions)"),
    "state": (("state",), None, "saved state: phi >= its target fraction, or the jammed packing"),
    "target_packing_fraction": (("state",), "1", "requested fraction (NaN: the final packing)"),
    "shell": (("shell",), "1", "shell round(|n|), k = 2 pi n / L"),
}


def structure_file_dataset(values: dict[str, np.ndarray], coordinates: dict[str, np.ndarray],
                           attrs: dict) -> xr.Dataset:
    """The structure file's dataset from its arrays by name (the layout's, no more, no less)."""
    return laid_out("structure", VARIABLES, COORDINATES, values, coordinates, attrs)


def read_structure_file(path: Path) -> xr.Dataset:
    """A structure file, loaded (file closed); refused if it lacks a variable of the layout."""
    return check_layout("structure", path, read_netcdf(path), VARIABLES)
