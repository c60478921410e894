"""A file layout: each variable's dimensions, unit and meaning, in one table per format,
and the checks that a dataset built or read holds exactly that layout."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import xarray as xr

# name -> (dimensions, model unit or "1" or None for labels, long_name)
Layout = Mapping[str, tuple[tuple[str, ...], str | None, str]]


def _attributes(unit: str | None, long_name: str) -> dict[str, str]:
    return {"long_name": long_name} | ({"units": unit} if unit is not None else {})


def laid_out(kind: str, variables: Layout, coordinates: Layout, values: Mapping[str, np.ndarray],
             coordinate_values: Mapping[str, np.ndarray], attrs: dict) -> xr.Dataset:
    """The dataset of a ``kind`` file: ``values`` and ``coordinate_values`` (arrays by name)
    put on the layout's dimensions with its units and long names; a missing or unknown
    name is refused (ValueError naming it), so a writer cannot drift from its table."""
    for what, layout, given in (("variable", variables, values), ("coordinate", coordinates, coordinate_values)):
        missing, unknown = sorted(set(layout) - set(given)), sorted(set(given) - set(layout))
        if missing or unknown:
            raise ValueError(f"{kind} file: {what}s missing {missing}, not in the layout {unknown}")
    data = {name: (dims, np.asarray(values[name]), _attributes(unit, meaning))
            for name, (dims, unit, meaning) in variables.items()}
    coords = {name: (dims, np.asarray(coordinate_values[name]), _attributes(unit, meaning))
              for name, (dims, unit, meaning) in coordinates.items()}
    return xr.Dataset(data, coords=coords, attrs=attrs)


def check_layout(kind: str, path, dataset: xr.Dataset, variables: Layout) -> xr.Dataset:
    """``dataset`` (read from ``path``) if it holds every variable of the layout; else a
    ValueError naming the file and what it lacks (a file of another format or version)."""
    missing = sorted(set(variables) - set(dataset.variables))
    if missing:
        raise ValueError(f"{path}: not a {kind} file of this version (lacks {', '.join(missing)})")
    return dataset
