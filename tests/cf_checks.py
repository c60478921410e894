"""Checks shared by the tests of the study's netCDF files."""

from __future__ import annotations

import re

import xarray as xr

MODEL_UNIT_WORDS = {"length", "force", "time", "mass"}  # formats.netcdf.UNIT_SYSTEM


def assert_cf_units(ds: xr.Dataset) -> None:
    """Every ``units`` is "1" (parsable by UDUNITS) and every ``unit_of`` is made of the
    model units of formats.netcdf.UNIT_SYSTEM; every numeric data variable has units."""
    for name in ds.variables:
        attrs = ds[name].attrs
        if name in ds.data_vars and ds[name].dtype.kind in "fiuc":
            assert "units" in attrs, name
        if "units" in attrs:
            assert attrs["units"] == "1", (name, attrs["units"])
            words = set(re.findall(r"[a-z]+", attrs.get("unit_of", "")))
            assert words <= MODEL_UNIT_WORDS, (name, attrs["unit_of"])
