"""The engine options that test the protocol choices the paper leaves unstated: the added
damping on velocities alone (``spin_drag: false``) and the packing taken as relaxed, with
no final relaxation (``final_state: as_relaxed``), on small systems."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from analysis.packing_checks import balance_report, packing_problems
from engine.checkpoint import run_fingerprint
from engine.contact_law import evaluate_contacts
from engine.params import ConfigError, engine_parameters
from engine.simulate import make_packing, parameters_from_args
from engine.state import DiskState
from engine_helpers import contact_force_components
from formats.packing import read_packing, read_trace

FAST = Path(__file__).with_name("fast_engine.yaml")
N = 64
LITERAL = ["relaxation=fixed", "relaxation_time=5.0", "final_state=as_relaxed", "spin_drag=false"]


def packing(tmp_path_factory, name: str, *settings: str, seed: int = 3):
    params = parameters_from_args(FAST, list(settings))
    out = tmp_path_factory.mktemp(name) / "packing.nc"
    make_packing(params, N, seed, out, checkpoint_dir=out.parent / "ckpt", verbose=False)
    return params, read_packing(out)


@pytest.fixture(scope="module", params=[LITERAL, ["final_state=as_relaxed"]], ids=["literal", "as_relaxed_spin_drag"])
def taken(request, tmp_path_factory):
    return packing(tmp_path_factory, "taken", *request.param)


def stored_contacts(ds) -> tuple[np.ndarray, np.ndarray]:
    """The file's contacts summed per grain, Eq. (total): (N, 2) forces and (N,) torques
    (the paper's rolling law: the lever |r_ij|/2 on both grains)."""
    i, j, force = ds["contact_i"].values, ds["contact_j"].values, ds["force"].values
    _, f_t = contact_force_components(ds)
    torque = -0.5 * np.linalg.norm(ds["branch"].values, axis=1) * f_t
    net, tau = np.zeros((N, 2)), np.zeros(N)
    np.add.at(net, i, force)
    np.add.at(net, j, -force)
    np.add.at(tau, i, torque)
    np.add.at(tau, j, torque)
    return net, tau


def test_the_packing_is_the_first_relaxed_state_in_the_window_as_it_is(taken):
    """No final relaxation: the trace ends with the relaxation that brought P into the
    window, the file's P is that state's, and its grains still move."""
    params, ds = taken
    rows = read_trace(ds)
    assert "final" not in [row.kind for row in rows]
    assert rows[-1].kind == "relax"
    assert abs(ds.attrs["pressure"] / params.target_pressure - 1) <= params.pressure_tolerance
    assert rows[-1].pressure == pytest.approx(ds.attrs["pressure"], rel=1e-3)
    speeds = np.hypot(*ds["velocity"].values.T)
    assert np.max(speeds) > 0 and np.max(np.abs(ds["angular_velocity"].values)) > 0
    assert ds.attrs["engine_final_state"] == "as_relaxed"


def test_its_net_forces_are_the_contact_sums_without_the_drag(taken):
    """The stored net force and torque are the contacts' sums (LAMMPS's net force with the
    added drag -gamma v, -gamma' w taken back out), to round-off of the mean contact force,
    with the contacts' damping terms at the grains' velocities; and the residual is
    max |F_i| over the mean contact force."""
    params, ds = taken
    net, tau = stored_contacts(ds)
    force = ds["force"].values
    scale = np.mean(np.linalg.norm(force, axis=1))
    assert np.max(np.abs(net - ds["net_force"].values)) < 1e-10 * scale
    assert np.max(np.abs(tau - ds["net_torque"].values)) < 1e-10 * scale * params.radius_large
    assert ds.attrs["max_force_residual"] == pytest.approx(np.max(np.linalg.norm(net, axis=1)) / scale, abs=1e-10)


def test_its_contact_forces_carry_the_damping_of_the_moving_state(taken):
    """The stored forces are Eq. (forces) at the stored velocities (NumPy reference law),
    and differ from those of the same contacts at rest by the damping terms."""
    params, ds = taken
    state = DiskState(positions=ds["position"].values, radii=ds["radius"].values,
                      box=(ds.attrs["box_length_x"], ds.attrs["box_length_y"]),
                      velocities=ds["velocity"].values, omegas=ds["angular_velocity"].values)
    pairs = np.stack([ds["contact_i"].values, ds["contact_j"].values], axis=1)
    law = params.law()
    history = ds["tangential_displacement"].values
    moving = evaluate_contacts(pairs, state.positions, state.velocities, state.omegas, state.radii, state.box,
                               history, law)
    at_rest = evaluate_contacts(pairs, state.positions, 0 * state.velocities, 0 * state.omegas, state.radii,
                                state.box, history, law)
    scale = np.mean(np.linalg.norm(ds["force"].values, axis=1))
    assert np.max(np.abs(moving.force - ds["force"].values)) < 1e-10 * scale
    assert np.max(np.abs(at_rest.force - ds["force"].values)) > 0


def test_the_checks_report_its_residuals_without_refusing_it(taken):
    """A packing taken as relaxed passes the checks that hold of any state of the protocol
    (compression only, Coulomb bound on the capped force, its trace) whatever its residual,
    which the report gives; a balanced packing with the same residual is refused."""
    _, ds = taken
    assert packing_problems(ds) == []
    unbalanced = ds.copy(deep=True)
    unbalanced.attrs["max_force_residual"] = 0.3
    assert packing_problems(unbalanced) == []
    assert "max_force_residual = 0.3" in balance_report(unbalanced) and "as_relaxed" in balance_report(unbalanced)
    unbalanced.attrs["engine_final_state"] = "balanced"
    assert any("max_force_residual = 0.3 > final_force_tolerance" in p for p in packing_problems(unbalanced))
    broken = ds.copy(deep=True)
    broken.attrs["max_torque_residual"] = float("nan")
    assert any("max_torque_residual = nan is not finite" in p for p in packing_problems(broken))
    broken = ds.copy(deep=True)
    broken.attrs["pressure"] = 1.2 * broken.attrs["engine_target_pressure"]
    assert any("outside the target window" in p for p in packing_problems(broken))


def test_the_coulomb_check_of_a_moving_state_bounds_the_capped_force(taken):
    """Under coulomb_cap = elastic the law caps |F_t| at mu times the elastic normal force;
    a tangential force beyond it on one contact is found."""
    params, ds = taken
    assert params.coulomb_cap == "elastic"
    bad = ds.copy(deep=True)
    n = bad["branch"].values[0] / np.linalg.norm(bad["branch"].values[0])
    bad["force"].values[0] += 3.0 * params.mu * np.linalg.norm(bad["force"].values[0]) * np.array([-n[1], n[0]])
    assert any("beyond the Coulomb bound" in p for p in packing_problems(bad))


def test_the_final_relaxation_drags_spins_without_spin_drag(tmp_path):
    """spin_drag: false acts on the compression and its relaxations only: the final
    relaxation of a balanced packing drags spins at final_damping as the reference does
    (the input deck, taken when the packing is measured: no spin drag first, the final
    relaxation's last)."""
    params = parameters_from_args(FAST, ["spin_drag=false"])
    out = tmp_path / "packing.nc"
    make_packing(params, N, 3, out, verbose=False)
    ds = read_packing(out)
    drags = [float(line.split()[-1]) for line in ds.attrs["lammps_input"].splitlines()
             if line.startswith("fix hm_spin_drag all viscous/sphere")]
    assert drags[0] == 0.0 and drags[-1] == params.spin_damping(params.final_damping) > 0
    assert packing_problems(ds) == [] and ds.attrs["max_force_residual"] <= params.final_force_tolerance


def test_settings_recorded_before_the_new_options_match_their_neutral_values():
    """A packing file from before spin_drag and final_state existed (no such attributes)
    counts as made with spin_drag: true, final_state: balanced, and as nothing else."""
    from formats.packing import engine_settings_differences

    older = {"engine_mu": 1.0}
    assert engine_settings_differences(older, {"mu": 1.0, "spin_drag": True, "final_state": "balanced"}) == []
    assert engine_settings_differences(older, {"mu": 1.0, "spin_drag": False}) == ["spin_drag: absent != 0"]


def test_without_spin_drag_a_free_disk_keeps_its_spin():
    """spin_drag: false: the added damping slows velocities as exp(-gamma t) and leaves the
    spin of a disk out of contact as it is; with it, the spin decays."""
    from engine.lammps_system import define_monitors, read_state
    from engine_helpers import lammps_with, law

    start = DiskState(positions=np.array([[2.0, 2.0], [6.0, 6.0]]), radii=np.array([0.35, 0.49]), box=(8.0, 8.0),
                      velocities=np.array([[1e-3, 0.0], [0.0, -2e-3]]), omegas=np.array([3e-3, -1e-3]))
    ends = {}
    for spin_drag in (False, True):
        params = engine_parameters({"spin_drag": spin_drag, "global_damping": 10.0})
        lmp = lammps_with(start, law("A"), timestep=1e-4)
        define_monitors(lmp, params.global_damping, params.compression_spin_damping())
        lmp.command("run 2000")  # t = 0.2
        ends[spin_drag] = read_state(lmp)
        lmp.close()
    np.testing.assert_allclose(ends[False].velocities, start.velocities * np.exp(-10.0 * 0.2), rtol=2e-3)
    assert np.array_equal(ends[False].omegas, start.omegas)
    assert np.all(np.abs(ends[True].omegas) < 0.5 * np.abs(start.omegas))


def test_the_new_options_at_their_defaults_keep_the_old_checkpoints():
    """spin_drag: true and final_state: balanced are what the engine did before they
    existed: at those values they leave the run's fingerprint as it was, so a checkpoint
    written before them is resumed; any other value makes another run."""
    params = engine_parameters({})
    assert params.spin_drag is True and params.final_state == "balanced"

    class Older:  # the same parameters, as an engine without the two keys had them
        def as_dict(self):
            return {k: v for k, v in params.as_dict().items() if k not in ("spin_drag", "final_state")}

    assert run_fingerprint(params, 64, 1) == run_fingerprint(Older(), 64, 1)
    for change in ({"spin_drag": False}, {"final_state": "as_relaxed"}):
        assert run_fingerprint(engine_parameters(change), 64, 1) != run_fingerprint(params, 64, 1)


def test_the_new_options_are_checked():
    with pytest.raises(ConfigError, match="engine.final_state = 'static': expected one of balanced, as_relaxed"):
        engine_parameters({"final_state": "static"})
    with pytest.raises(ConfigError, match="engine.spin_drag = 1: expected true or false"):
        engine_parameters({"spin_drag": 1})
    spins = 0.25 * (0.35**2 + 0.49**2)  # <R^2> / 2, the moment of inertia over the mass
    assert engine_parameters({"spin_drag": False}).compression_spin_damping() == 0.0
    assert engine_parameters({"global_damping": 2.0}).compression_spin_damping() == pytest.approx(2.0 * spins)
    assert engine_parameters({"spin_drag": False}).spin_damping(10.0) == pytest.approx(10.0 * spins)
