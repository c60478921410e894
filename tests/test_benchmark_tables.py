"""The benchmark sweep table (benchmarks/sweep_table.py) on records of known answer: paired
differences seed by seed, and the cost of a resumed run counted over all its processes."""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

import numpy as np
import pytest

from analysis.windows import FitWindows
from test_ensemble import spectra

ROOT = Path(__file__).resolve().parents[1]


def sweep_table():
    spec = importlib.util.spec_from_file_location("sweep_table", ROOT / "benchmarks" / "sweep_table.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


SETTINGS = {"low_k_shells": 2, "confidence": 0.95, "windows": FitWindows((1, 4), (0.1, 0.4), 6)}
PHI = {1: 0.790, 2: 0.793, 3: 0.786}  # the reference's packing fraction per seed, spread as in a sweep


def record(folder: Path, seed: int, spectrum: str, phi: float, **cost) -> dict:
    return {"folder": folder, "seed": seed, "status": "ok", "spectrum": spectrum, "md_steps": 1000 * seed,
            "packing_fraction": phi, "jamming_packing_fraction": phi - 0.001, "pressure": 10.0, "coordination": 2.8,
            "sliding_fraction": 0.1, "rollbacks": 0, "max_force_residual": 1e-9, "max_torque_residual": 1e-9,
            "divergence_residual": 1e-12, "radial_12_residual": 1e-12, "radial_34_residual": 1e-12,
            "peak_rss_mb": 100.0, "resumed": False, "cpu_seconds": 50.0, "wall_seconds": 60.0,
            "packing_wall_seconds": 60.0} | cost


@pytest.fixture
def records(tmp_path):
    """Two points of three seeds on the same spectra; "adaptive" = "fixed" + 0.002 in phi,
    its seed 2 resumed once (last process 20 s, the packing 300 s in all)."""
    out = []
    for point in ("fixed", "adaptive"):
        folder = tmp_path / point
        folder.mkdir()
        for seed, ds in zip(PHI, spectra(3), strict=True):
            ds.to_netcdf(folder / f"seed{seed}.spectrum.nc")
            cost = {"resumed": True, "wall_seconds": 20.0, "cpu_seconds": 19.0, "packing_wall_seconds": 300.0} \
                if (point, seed) == ("adaptive", 2) else {}
            shift = 0.002 if point == "adaptive" else 0.0
            out.append(record(folder, seed, f"seed{seed}.spectrum.nc", PHI[seed] + shift, **cost))
    return out


def test_paired_differences_remove_the_seed_scatter(records):
    fixed, adaptive = sweep_table().sweep_rows(records, ["fixed", "adaptive"], [0, 1], SETTINGS)
    assert adaptive["pairing"] == "paired"
    assert adaptive["d_phi"] == pytest.approx(0.002, abs=1e-12)
    assert adaptive["d_phi_se"] == pytest.approx(0.0, abs=1e-12)  # the seeds' spread (sd 0.0035) cancels
    assert fixed["phi_se"] == pytest.approx(np.std(list(PHI.values()), ddof=1) / np.sqrt(3))
    assert adaptive["rel_d_C11_paired"] == pytest.approx(0.0, abs=1e-12)  # same spectra
    assert np.isfinite(adaptive["C11_low_k"]) and adaptive["C11_low_k"] > 0


def test_a_resumed_run_costs_its_packing_time_and_is_left_out_of_cpu(records):
    fixed, adaptive = sweep_table().sweep_rows(records, ["fixed", "adaptive"], [0, 1], SETTINGS)
    assert fixed["wall_s"] == pytest.approx(60.0)
    assert adaptive["wall_s"] == pytest.approx((60.0 + 300.0 + 60.0) / 3)  # not the last process's 20 s
    assert adaptive["cpu_s"] == pytest.approx(50.0)  # the resumed record's 19 s counts one process only
    assert adaptive["wall_ratio"] == pytest.approx(140.0 / 60.0)


def test_a_failed_run_costs_its_last_process(records):
    failed = {"folder": records[0]["folder"], "seed": 4, "status": "failed", "error": "timestep refused",
              "wall_seconds": 7.0, "cpu_seconds": 7.0, "peak_rss_mb": 90.0}
    rows = sweep_table().sweep_rows(records[:3] + [failed], ["fixed"], [0], SETTINGS, compare=False)
    assert rows[0]["runs"] == 4 and rows[0]["ok"] == 3
    assert rows[0]["wall_s"] == pytest.approx((3 * 60.0 + 7.0) / 4)
    assert rows[0]["failures"] == "timestep refused"


def run_point():
    spec = importlib.util.spec_from_file_location("run_point", ROOT / "benchmarks" / "run_point.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def study_packing(tmp_path_factory):
    """A small packing made as a study makes it, and the engine settings it was made with (JSON)."""
    import json

    import yaml

    from engine.simulate import make_packing, parameters_from_args

    settings = yaml.safe_load((ROOT / "tests" / "fast_engine.yaml").read_text())["engine"]
    engine_json = json.dumps(settings, sort_keys=True)
    out = tmp_path_factory.mktemp("study") / "seed3.nc"
    make_packing(parameters_from_args(None, [], engine_json), 32, 3, out, verbose=False)
    return out, settings


def test_a_reused_packing_gives_the_record_of_the_file(study_packing, tmp_path):
    import json

    from formats.packing import read_packing

    path, settings = study_packing
    record = run_point().run(json.dumps(settings), 32, 3, 4, 1e-12, tmp_path / "s.spectrum.nc", tmp_path / "ckpt",
                             reuse=path)
    a = read_packing(path).attrs
    assert record["status"] == "ok" and record["reused"] == str(path) and not record["resumed"]
    assert record["packing_fraction"] == a["packing_fraction"] and record["md_steps"] == a["md_steps"]
    assert record["wall_seconds"] == record["packing_wall_seconds"] == a["wall_seconds"]  # the file's own cost
    assert record["cpu_seconds"] is None and record["peak_rss_mb"] is None  # not this process's
    assert (tmp_path / "s.spectrum.nc").exists() and not (tmp_path / "ckpt").exists()
    assert record["engine_code_digest"] == a["engine_code_digest"] and record["reused_same_engine_code"] is True


def test_a_reused_packing_of_other_engine_code_is_reported(study_packing, tmp_path):
    """The settings must match; the code is reported: another digest (an edited engine) gives
    False, a file made before the digest existed gives null."""
    import json

    import netCDF4

    path, settings = study_packing
    for digest, expected in (("0123456789abcdef", False), (None, None)):
        copy = tmp_path / f"{digest}.nc"
        copy.write_bytes(path.read_bytes())
        with netCDF4.Dataset(copy, "a") as handle:
            if digest is None:
                handle.delncattr("engine_code_digest")
            else:
                handle.setncattr("engine_code_digest", digest)
        record = run_point().run(json.dumps(settings), 32, 3, 4, 1e-12, tmp_path / f"{digest}.spectrum.nc",
                                 tmp_path / "ckpt", reuse=copy)
        assert record["status"] == "ok" and record["reused_same_engine_code"] is expected
        assert record["engine_code_digest"] == digest


@pytest.mark.parametrize("change, named", [({"mu": 0.5}, "mu: 1.0 != 0.5"), ({"n": 64}, "n_particles: 32 != 64"),
                                           ({"seed": 4}, "seed: 3 != 4")])
def test_a_packing_of_other_settings_is_refused_naming_them(study_packing, tmp_path, change, named):
    import json

    path, settings = study_packing
    engine = settings | {k: v for k, v in change.items() if k not in ("n", "seed")}
    with pytest.raises(ValueError, match=re.escape(named)):
        run_point().run(json.dumps(engine), change.get("n", 32), change.get("seed", 3), 4, 1e-12,
                        tmp_path / "s.spectrum.nc", tmp_path / "ckpt", reuse=path)
    assert not (tmp_path / "s.spectrum.nc").exists()


def test_the_low_k_standard_error_keeps_the_shells_covariance(tmp_path):
    """Packings whose spectra differ by an amplitude a_i alone: shells 1 and 2 rise and
    fall together, each packing's share of the ensemble's low-k C_ring_11 is proportional
    to (a_i - <a>)^2, and the standard error is that scatter's (relative: sd / mean /
    sqrt(n)); combining the two shells' errors as independent would give less, by a
    factor (C_1 + C_2) / sqrt(C_1^2 + C_2^2) up to sqrt(2)."""
    amplitudes = np.random.default_rng(5).uniform(0.5, 2.0, 12)
    base = spectra(1)[0]
    records = []
    for seed, amplitude in enumerate(amplitudes, start=1):
        ds = base.copy(deep=True)
        for name in ("sigma_k_real", "sigma_k_imag"):
            ds[name] = ds[name] * amplitude
        ds.to_netcdf(tmp_path / f"seed{seed}.spectrum.nc")
        records.append(record(tmp_path, seed, f"seed{seed}.spectrum.nc", 0.79))
    numbers = sweep_table().ensemble_numbers(records, 2, SETTINGS["windows"], 0.95)
    shares = (amplitudes - amplitudes.mean()) ** 2
    expected = shares.std(ddof=1) / shares.mean() / np.sqrt(len(shares))
    assert numbers["C11_low_k_se"] / numbers["C11_low_k"] == pytest.approx(expected, rel=1e-9)
