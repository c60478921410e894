"""Atomic file writes shared by every writer of the study (packings, spectra, ensembles,
tables, figures): write to a temporary name in the destination folder, then rename, so
that a reader or a resumed workflow never sees a half-written file.  The temporary file
gets the permissions an ordinary new file would (0666 minus the umask), not mkstemp's
0600, so results on shared storage are readable by others."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import xarray as xr


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def check_output_path(out: Path, argument: str = "--out") -> None:
    """Refuse, before any work, an output file that cannot be written (a folder, a folder
    that cannot be made, or one without write permission); the message names ``argument``."""
    out = Path(out)
    if out.is_dir():
        raise ValueError(f"{argument} {out}: is a folder, not a file name")
    folder = out.parent
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise ValueError(f"{argument} {out}: cannot create its folder ({error.strerror})") from None
    if not os.access(folder, os.W_OK | os.X_OK):
        raise ValueError(f"{argument} {out}: its folder {folder} is not writable")


def temporary_beside(out: Path, suffix: str = ".tmp") -> Path:
    """An empty temporary file next to ``out`` (its folder created), mode 0666 & ~umask."""
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{out.name}.", suffix=suffix, dir=out.parent)
    os.close(fd)
    os.chmod(tmp, 0o666 & ~_umask())
    return Path(tmp)


# global attributes of every netCDF file the study writes (CF conventions, section 2.6)
UNIT_SYSTEM = ("model units of the paper (Sec. II): mass = one disk's mass, length = the unit of the radii "
               "R1 = 0.35, R2 = 0.49, time = the unit that goes with k_n' = 2e6, force = mass length / time^2; "
               "2D: pressure and stress in force/length. Every number is a pure number in these units, so its "
               "CF `units` is '1' (UDUNITS-parsable) and its `unit_of` attribute names the model unit it counts "
               "(e.g. 'force/length'); pure numbers have units '1' and no unit_of")
REFERENCES = ("A. Lemaitre, C. Mondal, I. Procaccia, S. Roy, Stress correlations in frictional granular media, "
              "Phys. Rev. B 103, 054110 (2021), doi:10.1103/PhysRevB.103.054110")


def netcdf_global_attributes(title: str, source: str, history: str) -> dict[str, str]:
    """Conventions, title, source, history (UTC time stamp + what made the file), references
    and the unit system, for a dataset's attrs."""
    import datetime

    stamp = datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%dT%H:%M:%SZ")
    return {"Conventions": "CF-1.10", "title": title, "source": source, "history": f"{stamp}: {history}",
            "references": REFERENCES, "unit_system": UNIT_SYSTEM}


def compressed_encoding(dataset) -> dict:
    """zlib level 4 for every data variable (netCDF4), shuffle on."""
    return {name: {"zlib": True, "complevel": 4, "shuffle": True}
            for name, variable in dataset.data_vars.items() if variable.dtype.kind in "fiu"}


def cf_units(dataset: xr.Dataset) -> xr.Dataset:
    """A copy of ``dataset`` whose ``units`` follow :data:`UNIT_SYSTEM`: a variable whose
    ``units`` names a model unit (``"length"``, ``"force/length"``, ...) gets ``units = "1"``
    and ``unit_of`` = that unit; ``"1"`` stays as it is.  Writers name model units; this is
    the one place that turns them into CF attributes (idempotent)."""
    out = dataset.copy()
    for name in list(out.variables):
        attrs = dict(out[name].attrs)
        units = attrs.get("units")
        if units is not None and units != "1":
            attrs["units"], attrs["unit_of"] = "1", units
            out[name].attrs = attrs
    return out


def read_netcdf(path: Path) -> xr.Dataset:
    """A netCDF file of the study, loaded into memory and closed."""
    return xr.load_dataset(path, engine="netcdf4")


def read_attributes(path: Path) -> dict:
    """The global attributes of a netCDF file (its arrays are not read)."""
    with xr.open_dataset(path, engine="netcdf4") as ds:
        return dict(ds.attrs)


def model_unit(variable: xr.DataArray) -> str:
    """The model unit a variable of a study file counts (its ``unit_of``; "1" for a pure number)."""
    return variable.attrs.get("unit_of", variable.attrs.get("units", "1"))


def write_atomically(dataset: xr.Dataset, path: Path) -> None:
    """Write a netCDF file (compressed; units as :func:`cf_units` makes them) to a temporary
    name in its folder and rename it into place, so that a reader (or a resumed workflow)
    never sees it half-written."""
    path = Path(path)
    tmp = temporary_beside(path)
    dataset = cf_units(dataset)
    try:
        dataset.to_netcdf(tmp, engine="netcdf4", encoding=compressed_encoding(dataset))
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
