"""The file formats' layouts: a writer cannot drift from its table, a reader refuses a file
of another format, and what is written reads back with the documented units."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from cf_checks import assert_cf_units
from formats import ensemble, structure
from formats.ensemble import ensemble_file_dataset, read_ensemble
from formats.netcdf import write_atomically
from formats.packing import read_packing
from formats.structure import read_structure_file, structure_file_dataset
from formats.tables import read_csv, write_csv


def arrays(layout, sizes: dict[str, int]) -> dict[str, np.ndarray]:
    return {name: np.zeros([sizes[d] for d in dims]) for name, (dims, _, _) in layout.items()}


SIZES = {"a": 4, "b": 4, "kx": 3, "ky": 3, "shell": 2, "radius": 5, "m": 3, "r": 6, "sample": 2,
         "seed": 2, "state": 3}


def test_an_ensemble_file_holds_its_layout_and_reads_back(tmp_path):
    ds = ensemble_file_dataset(arrays(ensemble.VARIABLES, SIZES), arrays(ensemble.COORDINATES, SIZES), {"nu": 1.0})
    write_atomically(ds, tmp_path / "e.nc")
    back = read_ensemble(tmp_path / "e.nc")
    assert set(back.data_vars) == set(ensemble.VARIABLES) and back.attrs["nu"] == 1.0
    assert back["C_radial"].dims == ("a", "b", "kx", "ky")
    assert back["C_radial"].attrs["unit_of"] == ensemble.STRESS2
    assert_cf_units(back)


def test_a_structure_file_holds_its_layout_and_reads_back(tmp_path):
    ds = structure_file_dataset(arrays(structure.VARIABLES, SIZES), arrays(structure.COORDINATES, SIZES), {})
    write_atomically(ds, tmp_path / "s.nc")
    back = read_structure_file(tmp_path / "s.nc")
    assert back["S_density"].dims == ("seed", "state", "shell") and back["pressure"].attrs["unit_of"] == "force/length"
    assert_cf_units(back)


def test_a_writer_cannot_leave_out_or_add_a_variable():
    values = arrays(ensemble.VARIABLES, SIZES)
    del values["V_P"]
    with pytest.raises(ValueError, match=r"ensemble file: variables missing \['V_P'\]"):
        ensemble_file_dataset(values, arrays(ensemble.COORDINATES, SIZES), {})
    values = arrays(structure.VARIABLES, SIZES) | {"extra": np.zeros(2)}
    with pytest.raises(ValueError, match=r"not in the layout \['extra'\]"):
        structure_file_dataset(values, arrays(structure.COORDINATES, SIZES), {})


def test_a_reader_refuses_a_file_of_another_format(tmp_path):
    xr.Dataset({"position": (("particle", "xy"), np.zeros((2, 2)))}).to_netcdf(tmp_path / "other.nc")
    for read, kind in ((read_ensemble, "ensemble"), (read_structure_file, "structure"), (read_packing, "packing")):
        with pytest.raises(ValueError, match=f"other.nc: not a {kind} file of this version"):
            read(tmp_path / "other.nc")


def test_a_csv_table_reads_back_as_written(tmp_path):
    write_csv([{"a": 1, "b": 2.5}, {"a": 3}], ["a", "b"], tmp_path / "t.csv")
    assert read_csv(tmp_path / "t.csv") == [{"a": "1", "b": "2.5"}, {"a": "3", "b": ""}]
