"""Spectrum files: layout, values, and refusal of bad packings."""

from __future__ import annotations

import numpy as np
import xarray as xr

from analysis.spectrum import hardy_spectrum_direct
from analysis.spectrum_file import main
from cf_checks import assert_cf_units
from engine.cell import PeriodicCell
from formats.spectrum import complex_values
from test_balance import balanced_network


def packing_file(path, network, **attrs):
    ds = xr.Dataset(
        {"position": (("particle", "xy"), network.positions),
         "contact_i": ("contact", network.contact_i), "contact_j": ("contact", network.contact_j),
         "branch": (("contact", "xy"), network.branch), "force": (("contact", "xy"), network.force)},
        coords={"xy": ["x", "y"]},
        attrs={"box_length_x": network.box_length, "box_length_y": network.box_length, "mu": 1.0, "model": "A",
               "protocol": "standard", "seed": 3, **attrs})
    ds.to_netcdf(path)
    return path


def test_spectrum_file_layout_and_values(tmp_path):
    net = balanced_network(2)
    packing = packing_file(tmp_path / "packing.nc", net)
    out = tmp_path / "spectrum.nc"
    assert main([str(packing), str(out), "--n-max", "6", "--tolerance", "1e-12"]) == 0
    ds = xr.open_dataset(out)
    assert ds["sigma_k_real"].dims == ("component", "kx", "ky")
    assert list(ds["component"].values) == ["sigma1", "sigma2", "sigma3", "sigma4"]
    assert np.allclose(ds["kx"].values, 2 * np.pi * np.arange(-6, 7) / net.box_length)
    reference = hardy_spectrum_direct(net, 6).values
    assert np.max(np.abs(complex_values(ds) - reference)) < 1e-12 * np.max(np.abs(reference))
    assert ds.attrs["divergence_residual"] < 1e-11 and ds.attrs["radial_12_residual"] < 1e-11
    assert ds.attrs["tolerance"] == 1e-12 and ds.attrs["method"] == "nufft"
    assert ds.attrs["mu"] == 1.0 and ds.attrs["seed"] == 3
    for name in ("sigma_k_real", "sigma_k_imag", "kx", "ky"):
        assert ds[name].attrs["units"]


def test_bad_packing_gives_an_error_and_no_file(tmp_path, capsys):
    net = balanced_network(2)
    force = net.force.copy()
    force[3, 0] = np.nan
    bad = type(net)(net.positions, net.contact_i, net.contact_j, net.branch, force, net.box_length)
    packing = packing_file(tmp_path / "packing.nc", bad)
    out = tmp_path / "spectrum.nc"
    assert main([str(packing), str(out), "--n-max", "4", "--tolerance", "1e-12"]) == 1
    assert "force has NaN" in capsys.readouterr().err
    assert not out.exists() and sorted(p.name for p in tmp_path.iterdir()) == ["packing.nc"]


def test_a_spectrum_file_records_its_packing(tmp_path):
    """Provenance: the spectrum names the packing it came from and its checksum."""
    import hashlib

    import numpy as np
    import xarray as xr

    from analysis.spectrum_file import make_spectrum_file
    from formats.netcdf import write_atomically

    box = 4.0
    position = np.array([[0.5, 0.5], [1.1, 0.5], [2.5, 3.9], [2.5, 0.2]])
    i, j = np.array([0, 2]), np.array([1, 3])
    branch = position[i] - position[j]
    branch = PeriodicCell.square(box).minimum_image(branch)  # as the engine writes it
    packing = xr.Dataset(
        {"position": (("particle", "xy"), position), "radius": ("particle", np.full(4, 0.35)),
         "contact_i": ("contact", i), "contact_j": ("contact", j), "branch": (("contact", "xy"), branch),
         "force": (("contact", "xy"), np.array([[-1.0, 0.1], [0.2, 0.8]]))},
        attrs={"box_length_x": box, "box_length_y": box, "mu": 1.0, "model": "A", "protocol": "standard", "seed": 1})
    write_atomically(packing, tmp_path / "p.nc")
    ds = make_spectrum_file(tmp_path / "p.nc", tmp_path / "s.nc", 4, 0.0, method="direct")
    assert ds.attrs["source_packing"] == str(tmp_path / "p.nc")
    assert ds.attrs["source_packing_sha256"] == hashlib.sha256((tmp_path / "p.nc").read_bytes()).hexdigest()
    assert ds.attrs["Conventions"] == "CF-1.10" and ds["component"].attrs["long_name"]
    written = xr.load_dataset(tmp_path / "s.nc")
    assert_cf_units(written)
    assert written["sigma_k_real"].attrs["unit_of"] == "force/length"


def test_results_are_written_atomically_with_the_umask_permissions(tmp_path):
    """Every writer (netCDF, tables, figures) leaves mode 0666 minus the umask (0644 under
    022, readable by others on shared storage), not mkstemp's 0600, and no temporary file."""
    import os
    import stat

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from formats.netcdf import write_atomically
    from formats.tables import save_figure, write_csv, write_text

    old = os.umask(0o022)
    try:
        write_atomically(xr.Dataset({"a": ("x", np.arange(3.0))}), tmp_path / "f.nc")
        write_csv([{"a": 1}], ["a"], tmp_path / "t.csv")
        write_text(["x"], tmp_path / "t.md")
        save_figure(plt.figure(), tmp_path / "fig")
        os.umask(0o077)
        write_text(["y"], tmp_path / "private.md")
    finally:
        os.umask(old)
    for name in ("f.nc", "t.csv", "t.md", "fig.pdf", "fig.png"):
        assert stat.S_IMODE((tmp_path / name).stat().st_mode) == 0o644, name
    assert stat.S_IMODE((tmp_path / "private.md").stat().st_mode) == 0o600
    assert sorted(p.name for p in tmp_path.iterdir() if p.name.startswith(".")) == []


def test_a_figure_redrawn_from_the_same_data_is_the_same_file(tmp_path):
    """formats.tables.save_figure: no creation date in the PDF, so redrawing the committed
    reference figures from the same ensembles leaves them unchanged, byte for byte."""
    import time

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from formats.tables import save_figure

    def draw(stem):
        fig = plt.figure()
        fig.add_subplot().plot([1, 2, 3], [2, 1, 3])
        save_figure(fig, tmp_path / stem)

    draw("first")
    time.sleep(1.1)  # a creation date is written to the second
    draw("second")
    for ext in ("pdf", "png"):
        assert (tmp_path / f"first.{ext}").read_bytes() == (tmp_path / f"second.{ext}").read_bytes(), ext
