"""Bad input stops with a message that names the problem, and leaves no packing file."""

from __future__ import annotations

import os
import re
from pathlib import Path

import numpy as np
import pytest

from engine import plugin_abi
from engine.params import ConfigError, engine_parameters
from engine.simulate import main, make_packing, parameters_from_args
from engine.state import DiskState

FAST = Path(__file__).with_name("fast_engine.yaml")


def run_cli(tmp_path, capsys, *settings: str) -> tuple[int, str, Path]:
    """The engine's command line, with a checkpoint folder beside the output (as the workflow)."""
    out = tmp_path / "packing.nc"
    args = ["--n-particles", "64", "--seed", "1", "--out", str(out), "--config", str(FAST), "--quiet",
            "--checkpoint-dir", str(tmp_path / "packing.ckpt")]
    for item in settings:
        args += ["--set", item]
    status = main(args)
    return status, capsys.readouterr().err, out


def assert_no_output(folder: Path) -> None:
    assert list(folder.iterdir()) == [], list(folder.iterdir())


@pytest.mark.parametrize("setting,message", [
    ("mu=-1", "engine.mu = -1.0: must be >= 0"),
    ("model=C", "engine.model = 'C': expected one of A, B"),
    ("timestep=0", "engine.timestep = 0.0: must be > 0"),
    ("protocol=slow", "engine.protocol = 'slow'"),
    ("stiffness=3", "engine.stiffness: unknown engine parameter"),
    ("kn=abc", "engine.kn = 'abc': expected a number"),
    ("adaptive_timestep=1", "engine.adaptive_timestep = 1: expected true or false"),
    ("compression_rate=5e-8", "engine.compression_rate is no longer a parameter: use strain_rate [1/time]"),
    ("stage_strain=2", "engine.stage_strain = 2.0: must be < 1"),
])
def test_bad_parameters_are_refused_before_running(tmp_path, capsys, setting, message):
    status, err, out = run_cli(tmp_path, capsys, setting)
    assert status == 1
    assert message in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err, err  # one line, no stack
    assert_no_output(tmp_path)


def test_parameter_errors_name_the_key():
    with pytest.raises(ConfigError, match="engine.initial_packing_fraction"):
        engine_parameters({"initial_packing_fraction": 1.2})


def test_too_large_timestep_stops_the_run_with_a_safe_value(tmp_path, capsys):
    status, err, out = run_cli(tmp_path, capsys, "adaptive_timestep=false", "timestep=0.01")
    assert status == 1
    assert plugin_abi.TIMESTEP_REFUSAL in err and "timestep too large" in err and "dt must be <=" in err
    assert_no_output(tmp_path)


def test_a_run_that_blows_up_is_stopped(tmp_path, capsys):
    # the timestep check switched off (steps_per_collision tiny): the dynamics explode
    status, err, out = run_cli(tmp_path, capsys, "adaptive_timestep=false", "timestep=0.05", "steps_per_collision=1e-6")
    assert status == 1
    assert any(cause in err for cause in plugin_abi.BLOW_UP_CAUSES)
    assert "the run blew up at dt = 0.05" in err and "the timestep check was off" in err
    assert_no_output(tmp_path)


def test_a_blown_up_run_names_a_safe_timestep(tmp_path, capsys):
    # checked every 10 steps, the run passes checks with contacts before it blows up; the
    # safe timestep quoted is the collision time then over 20 steps (engine.yaml's default)
    status, err, out = run_cli(tmp_path, capsys, "adaptive_timestep=false", "timestep=0.004", "steps_per_collision=1e-6",
                                "check_every=10")
    assert status == 1
    match = re.search(r"collision time was ([0-9.e+-]+), so a safe timestep is dt <= ([0-9.e+-]+) \(20 steps", err)
    assert match, err
    collision_time, safe = float(match.group(1)), float(match.group(2))
    assert safe == pytest.approx(collision_time / 20, rel=1e-2) and safe < 0.004
    assert_no_output(tmp_path)


def start_state(positions, box=(10.0, 10.0)) -> DiskState:
    return DiskState(positions=np.array(positions, dtype=float), radii=np.array([0.35, 0.49, 0.35]), box=box)


@pytest.mark.parametrize("positions,message", [
    ([[1.0, 1.0], [1.5, 1.0], [5.0, 5.0]], "particles 0 and 1 overlap by"),
    ([[1.0, 1.0], [3.0, 1.0], [10.5, 5.0]], "particle 2 at (10.5, 5.0) is outside the cell"),
    ([[1.0, 1.0], [3.0, 1.0], [np.nan, 5.0]], "NaN"),
])
def test_bad_start_is_refused(tmp_path, positions, message):
    params = parameters_from_args(FAST, [])
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        make_packing(params, 3, 0, tmp_path / "packing.nc", start=start_state(positions), verbose=False)
    assert_no_output(tmp_path)


def test_a_system_too_large_for_the_memory_is_refused_before_running(tmp_path):
    from engine.runtime import refuse_if_too_large

    refuse_if_too_large(10**6, available=24e9)  # 1e6 disks fit in 24 GB (measured: 1.5 GB)
    with pytest.raises(MemoryError, match=r"N = 100000000 disks need about 300 GB but 24 GB are available"):
        refuse_if_too_large(10**8, available=24e9)
    params = parameters_from_args(FAST, [])
    with pytest.raises(MemoryError, match="this machine holds up to about N ="):
        make_packing(params, 10**12, 1, tmp_path / "packing.nc", verbose=False)
    assert_no_output(tmp_path)


@pytest.mark.parametrize("args,message", [
    (["--n-particles", "3"], "--n-particles 3: need at least 16 disks"),
    (["--seed", "-3"], "--seed -3: must be a non-negative integer"),
])
def test_cli_arguments_are_refused_up_front_naming_the_argument(tmp_path, capsys, args, message):
    base = {"--n-particles": "64", "--seed": "1"}
    base.update(dict(zip(args[::2], args[1::2], strict=True)))
    argv = [item for pair in base.items() for item in pair] + ["--out", str(tmp_path / "p.nc"), "--config", str(FAST)]
    assert main(argv) == 1
    assert message in capsys.readouterr().err
    assert_no_output(tmp_path)


def test_a_launch_on_the_wrong_number_of_mpi_ranks_is_refused(tmp_path, capsys):
    """srun without a matching PMI starts N one-rank copies: each must refuse, not write."""
    argv = ["--n-particles", "64", "--seed", "1", "--out", str(tmp_path / "p.nc"), "--config", str(FAST)]
    assert main(argv + ["--expect-ranks", "2"]) == 1
    assert "--expect-ranks 2: LAMMPS runs on 1 MPI rank(s)" in capsys.readouterr().err
    assert_no_output(tmp_path)
    assert main(argv + ["--expect-ranks", "0"]) == 1
    assert "--expect-ranks 0: must be a positive integer" in capsys.readouterr().err


def test_a_folder_as_output_is_refused_before_the_simulation(tmp_path, capsys):
    assert main(["--n-particles", "64", "--seed", "1", "--out", str(tmp_path), "--config", str(FAST)]) == 1
    assert "is a folder, not a file name" in capsys.readouterr().err


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into any folder")
def test_an_unwritable_output_folder_is_refused_before_the_simulation(tmp_path, capsys):
    folder = tmp_path / "locked"
    folder.mkdir()
    folder.chmod(0o500)
    try:
        status = main(["--n-particles", "64", "--seed", "1", "--out", str(folder / "p.nc"), "--config", str(FAST)])
    finally:
        folder.chmod(0o700)
    assert status == 1 and "is not writable" in capsys.readouterr().err


def test_a_real_bug_keeps_its_traceback(monkeypatch):
    import engine.simulate as simulate

    def broken(*args, **kwargs):
        raise KeyError("nu_low")

    monkeypatch.setattr(simulate, "make_packing", broken)
    with pytest.raises(KeyError, match="nu_low"):
        main(["--n-particles", "64", "--seed", "1", "--out", "/tmp/never.nc", "--config", str(FAST)])


def test_quiet_prints_nothing(tmp_path, capsys):
    assert main(["--n-particles", "32", "--seed", "1", "--out", str(tmp_path / "p.nc"), "--config", str(FAST),
                 "--quiet"]) == 0
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err == ""


def test_the_spectrum_cli_refuses_a_bad_n_max(tmp_path, capsys):
    from analysis.spectrum_file import main as spectrum_main

    with pytest.raises(SystemExit) as stop:
        spectrum_main([str(tmp_path / "p.nc"), str(tmp_path / "s.nc"), "--n-max", "0", "--tolerance", "1e-12"])
    assert stop.value.code == 2 and "--n-max 0: must be at least 1" in capsys.readouterr().err
    assert_no_output(tmp_path)


def test_the_spectrum_cli_refuses_a_missing_packing_or_a_folder_as_output_up_front(tmp_path, capsys):
    from analysis.spectrum_file import main as spectrum_main

    with pytest.raises(SystemExit):
        spectrum_main([str(tmp_path / "p.nc"), str(tmp_path / "s.nc"), "--n-max", "4", "--tolerance", "1e-12"])
    assert f"packing {tmp_path / 'p.nc'}: no such file" in capsys.readouterr().err
    (tmp_path / "p.nc").write_bytes(b"")  # exists: the output is checked before the file is read
    with pytest.raises(SystemExit):
        spectrum_main([str(tmp_path / "p.nc"), str(tmp_path), "--n-max", "4", "--tolerance", "1e-12"])
    assert f"out {tmp_path}: is a folder, not a file name" in capsys.readouterr().err


def test_the_engine_defaults_are_config_engine_yaml():
    """One home for the defaults: the package's engine.yaml is config/engine.yaml itself."""
    from engine.params import DEFAULTS_FILE

    root = Path(__file__).resolve().parents[1]
    assert DEFAULTS_FILE.read_bytes() == (root / "config" / "engine.yaml").read_bytes()
