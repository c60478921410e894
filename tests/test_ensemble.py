"""The per-condition ensemble dataset, end to end on synthetic spectra."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from analysis.ensemble import ensemble_dataset, main
from analysis.spectrum import hardy_spectrum_nufft
from analysis.spectrum_file import checked_spectrum_dataset as spectrum_dataset
from cf_checks import assert_cf_units
from test_correlations import random_contacts

RADII = np.geomspace(1.0, 16.0 / 4, 16)  # the radii of V_P for the box of spectra() [length]


def spectra(count: int, box: float = 16.0, n_max: int = 8, seed: int = 0) -> list[xr.Dataset]:
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        net = random_contacts(rng, box * (1 + rng.uniform(-0.002, 0.002)))
        ds = spectrum_dataset(hardy_spectrum_nufft(net, n_max, 1e-10), "nufft", 1e-10,
                              {"mu": 1.0, "model": "A", "protocol": "standard"}, net.n_particles)
        ds.attrs["n_particles"] = 100
        out.append(ds)
    return out


def test_ensemble_of_normal_fluctuations():
    ds = ensemble_dataset(spectra(30), nu_window=(0.3, 3.5), eta_window=(1.0, 4.0), radii=RADII, confidence=0.95,
                          resamples=200)
    # independent random contacts: flat C_11 (nu ~ 0) and V_P ~ 1/R^2 (eta ~ 2)
    assert ds.attrs["nu_low"] < 0 < ds.attrs["nu_high"] or abs(ds.attrs["nu"]) < 0.15
    assert ds.attrs["eta"] == pytest.approx(2.0, abs=0.25)
    # each interval end carries its Monte Carlo error: positive, and far smaller than the interval
    for name in ("nu", "nu_block", "eta", "eta_grid", "nu_plus_eta_grid", "torque_alpha"):
        width = ds.attrs[f"{name}_high"] - ds.attrs[f"{name}_low"]
        for end in ("low", "high"):
            assert 0 < ds.attrs[f"{name}_{end}_mc"] < 0.2 * width, (name, end)
    # eta_grid = 2 - nu_V: its low end is nu_V's high one, with that end's error
    assert ds.attrs["eta_grid_low_mc"] == ds.attrs["nu_variance_high_mc"]
    assert ds.attrs["eta_grid_high_mc"] == ds.attrs["nu_variance_low_mc"]
    assert ds.attrs["n_samples"] == 30 and ds.attrs["mu"] == 1.0
    assert ds["C_radial"].dims == ("a", "b", "kx", "ky")
    assert np.all(ds["V_P_truncation"].values < 0.05)
    for name in ds.data_vars:
        assert ds[name].attrs["units"] and ds[name].attrs["long_name"], name
    assert ds["pressure_transform"].sizes == {"m": 3, "r": 64}
    # the per-sample rows are the terms of the shell means they stand for
    np.testing.assert_allclose(ds["C11_radial_per_sample"].mean("sample"), ds["C_radial_shell"][0, 0], rtol=1e-12)
    block = ds["C_radial_shell"].values[:2, :2].mean(axis=(0, 1))
    np.testing.assert_allclose(ds["C_pressure_block_per_sample"].mean("sample"), block, rtol=1e-12)


def test_ensemble_cli_writes_the_file(tmp_path):
    paths = []
    for i, ds in enumerate(spectra(4, seed=1)):
        paths.append(tmp_path / f"s{i}.nc")
        ds.to_netcdf(paths[-1])
    out = tmp_path / "ensemble.nc"
    assert main([*map(str, paths), "--out", str(out), "--nu-window", "0.3", "3.5", "--eta-window", "1", "4",
                 "--n-radii", "16", "--confidence", "0.95", "--resamples", "50"]) == 0
    written = xr.load_dataset(out)
    assert written.attrs["n_samples"] == 4
    assert_cf_units(written)
    assert written["C_radial"].attrs["unit_of"] == "(force/length)^2 length^2"


def test_ensemble_refuses_mixed_conditions():
    a, b = spectra(2), spectra(2, seed=3)
    b[0].attrs["mu"] = 0.0
    with pytest.raises(ValueError, match="disagree on mu"):
        ensemble_dataset(a + b, (0.3, 3.5), (1.0, 4.0), radii=RADII, confidence=0.95, resamples=10)


def test_an_ensemble_of_few_samples_warns(tmp_path, capsys):
    from analysis.ensemble import main as ensemble_main

    paths = []
    for i, ds in enumerate(spectra(2)):
        paths.append(tmp_path / f"s{i}.nc")
        ds.to_netcdf(paths[-1])
    status = ensemble_main([*map(str, paths), "--out", str(tmp_path / "e.nc"), "--nu-shells", "1", "3",
                            "--eta-window-fraction", "0.1", "0.25", "--n-radii", "16", "--confidence", "0.95",
                            "--resamples", "20"])
    err = capsys.readouterr().err
    assert status == 0 and "2 samples: bootstrap intervals over so few samples are unreliable" in err


@pytest.mark.parametrize("change,message", [
    (("--confidence", "1.5"), "--confidence 1.5: must lie in (0, 1)"),
    (("--resamples", "0"), "--resamples 0: need at least 10"),
    (("--nu-shells", "4", "2"), "--nu-shells 4 2: need 1 <= first < second"),
    (("--nu-shells", "0", "3"), "--nu-shells 0 3: need 1 <= first < second"),
    (("--eta-window-fraction", "-1", "0.2"), "--eta-window-fraction -1 0.2: need 0 < first < second <= 0.5"),
    (("--n-radii", "2"), "--n-radii 2: need at least 4"),
])
def test_ensemble_arguments_are_refused_before_reading_a_spectrum(tmp_path, capsys, change, message):
    """Each bad value stops the command line with its argument named; the spectrum files do
    not even exist, so nothing was read."""
    values = {"--nu-shells": ["1", "3"], "--eta-window-fraction": ["0.1", "0.25"], "--n-radii": ["16"],
              "--confidence": ["0.95"], "--resamples": ["50"]}
    values[change[0]] = list(change[1:])
    argv = ["missing1.nc", "missing2.nc", "--out", str(tmp_path / "e.nc")]
    argv += [item for key, value in values.items() for item in (key, *value)]
    with pytest.raises(SystemExit) as stop:
        main(argv)
    assert stop.value.code == 2 and message in capsys.readouterr().err
    assert not list(tmp_path.iterdir())


def test_an_ensemble_of_one_spectrum_or_into_a_folder_is_refused(tmp_path, capsys):
    common = ["--nu-shells", "1", "3", "--eta-window-fraction", "0.1", "0.25", "--n-radii", "16",
              "--confidence", "0.95", "--resamples", "50"]
    with pytest.raises(SystemExit):
        main(["one.nc", "--out", str(tmp_path / "e.nc"), *common])
    assert "1 spectrum file(s): an ensemble needs at least 2 samples" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["a.nc", "b.nc", "--out", str(tmp_path), *common])
    assert f"--out {tmp_path}: is a folder, not a file name" in capsys.readouterr().err


def test_a_stale_spectrum_is_refused_naming_it(tmp_path, capsys):
    """A spectrum whose packing was removed or made again since (its recorded sha256 is not
    the packing file's) stops the ensemble before anything is written."""
    from analysis.spectrum_file import file_sha256

    spectra_paths, packings = [], []
    for i, ds in enumerate(spectra(3)):
        packings.append(tmp_path / f"p{i}.nc")
        packings[-1].write_bytes(f"packing {i}".encode())  # only its bytes matter here
        ds.attrs["source_packing_sha256"] = file_sha256(packings[-1])
        spectra_paths.append(tmp_path / f"s{i}.nc")
        ds.to_netcdf(spectra_paths[-1])
    common = ["--nu-shells", "1", "3", "--eta-window-fraction", "0.1", "0.25", "--n-radii", "16",
              "--confidence", "0.95", "--resamples", "20"]
    assert main([*map(str, spectra_paths), "--out", str(tmp_path / "e.nc"), *common,
                 "--packings", *map(str, packings)]) == 0
    packings[1].write_bytes(b"packing 1, made again")
    packings[2].unlink()
    assert main([*map(str, spectra_paths), "--out", str(tmp_path / "f.nc"), *common,
                 "--packings", *map(str, packings)]) == 1
    err = capsys.readouterr().err
    assert f"{spectra_paths[1]}: computed from another version of {packings[1]}" in err
    assert f"{spectra_paths[2]}: its packing {packings[2]} does not exist" in err
    assert str(spectra_paths[0]) not in err and not (tmp_path / "f.nc").exists()
    with pytest.raises(SystemExit):
        main([*map(str, spectra_paths), "--out", str(tmp_path / "g.nc"), *common, "--packings", str(packings[0])])
    assert "--packings: 1 files for 3 spectra" in capsys.readouterr().err


def test_the_resamples_warning_asks_for_a_number_that_can_be_run():
    from analysis.ensemble import PRACTICAL_RESAMPLES, resamples_warning
    from analysis.fits import expanded_tail

    assert resamples_warning(2000, 0.95, 16) is None  # the reference's: ~30 draws beyond each end
    tail = expanded_tail(0.95, 5)
    few = resamples_warning(100, 0.95, 5)  # too few draws, and more of them cure it
    assert few is not None and f"use at least {int(np.ceil(10 / tail))}" in few
    assert resamples_warning(int(np.ceil(10 / tail)), 0.95, 5) is None
    two = resamples_warning(200, 0.95, 2)  # the expanded tail at n = 2 is ~1e-72: more samples are the cure
    assert two is not None and "use more samples" in two and "use at least" not in two
    assert 10 / expanded_tail(0.95, 2) > PRACTICAL_RESAMPLES
    assert expanded_tail(0.999, 2) == 0.0 and "use more samples" in resamples_warning(10**6, 0.999, 2)
