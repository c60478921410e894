"""End-to-end packings from the jamming protocol, on small systems."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from analysis.packing_checks import accepted_stages, packing_problems, stale_rollback_rows
from cf_checks import assert_cf_units
from engine.cell import PeriodicCell
from engine.code_digest import engine_code_digest
from engine.progress import Progress
from engine.simulate import make_packing, parameters_from_args
from engine_helpers import contact_force_components
from formats.packing import read_packing, read_structure, read_trace

FAST = Path(__file__).with_name("fast_engine.yaml")
N = 64

REQUIRED_VARIABLES = {
    "position": ("particle", "xy"), "radius": ("particle",), "velocity": ("particle", "xy"),
    "angular_velocity": ("particle",), "net_force": ("particle", "xy"), "net_torque": ("particle",),
    "contact_i": ("contact",), "contact_j": ("contact",), "branch": ("contact", "xy"),
    "force": ("contact", "xy"), "overlap": ("contact",), "tangential_displacement": ("contact",),
}
TRACE_COLUMNS = ["cycle", "kind", "strain", "log_strain", "packing_fraction", "pressure", "contacts", "sliding",
                 "max_speed", "mu", "md_steps", "timestep", "residual"]
REQUIRED_ATTRIBUTES = [
    "box_length_x", "box_length_y", "mu", "model", "protocol", "seed", "kn", "kt", "gamma_n", "gamma_t",
    "timestep", "target_pressure", "pressure", "packing_fraction", "max_force_residual",
    "max_torque_residual", "lammps_version", "software_version", "engine_code_digest", "jamming_packing_fraction",
    "max_relaxed_pressure",
    "Conventions", "title", "source", "history", "references", "unit_system", "sign_conventions",
]


def packing(tmp_path_factory, name: str, *settings: str, seed: int = 2):
    params = parameters_from_args(FAST, list(settings))
    out = tmp_path_factory.mktemp(name) / "packing.nc"
    make_packing(params, N, seed, out, checkpoint_dir=out.parent / "ckpt", verbose=False)
    assert not (out.parent / "ckpt").exists()  # checkpoint removed once the file is complete
    return params, read_packing(out)


@pytest.fixture(scope="module", params=[("A", "1.0", "standard", "paper"), ("B", "1.0", "standard", "paper"),
                                        ("A", "0.0", "standard", "paper"), ("A", "1.0", "friction_switch", "paper"),
                                        ("A", "1.0", "standard", "radius_weighted")],
                ids=["modelA", "modelB", "frictionless", "switch", "radius_weighted"])
def made(request, tmp_path_factory):
    model, mu, protocol, rolling = request.param
    return packing(tmp_path_factory, f"{model}{mu}{protocol}{rolling}", f"model={model}", f"mu={mu}",
                   f"protocol={protocol}", f"rolling={rolling}")


def test_file_has_the_documented_layout(made):
    _, ds = made
    for name, dims in REQUIRED_VARIABLES.items():
        assert ds[name].dims == dims, name
        assert ds[name].attrs["units"] and ds[name].attrs["long_name"], name
    assert list(ds["xy"].values) == ["x", "y"]
    for column in TRACE_COLUMNS:
        assert ds[f"trace_{column}"].dims == ("stage",), column
        assert ds[f"trace_{column}"].attrs["long_name"], column
    assert ds.attrs["engine_code_digest"] == engine_code_digest()  # made by this checkout's engine code
    for name in REQUIRED_ATTRIBUTES:
        assert name in ds.attrs, name
    assert ds.sizes["particle"] == N
    assert ds.attrs["Conventions"] == "CF-1.10" and "10.1103/PhysRevB.103.054110" in ds.attrs["references"]
    assert_cf_units(ds)
    assert ds["position"].attrs["unit_of"] == "length" and ds["trace_pressure"].attrs["unit_of"] == "force/length"
    deck = ds.attrs["lammps_input"]  # the input deck: the commands that defined the system
    assert "pair_style hertz/mindlin/2d" in deck and "fix hm_drag all viscous" in deck and "\nrun " not in deck


def test_final_state_is_in_mechanical_equilibrium(made):
    params, ds = made
    assert ds.attrs["max_force_residual"] <= params.final_force_tolerance
    assert ds.attrs["max_torque_residual"] <= params.final_force_tolerance
    assert np.all(ds["velocity"].values == 0) and np.all(ds["angular_velocity"].values == 0)
    mean_force = np.mean(np.linalg.norm(ds["force"].values, axis=1))
    assert np.max(np.linalg.norm(ds["net_force"].values, axis=1)) <= params.final_force_tolerance * mean_force


def test_pressure_is_the_virial_and_at_target(made):
    params, ds = made
    area = ds.attrs["box_length_x"] * ds.attrs["box_length_y"]
    virial = np.sum(ds["force"].values * ds["branch"].values) / (2 * area)
    assert virial == pytest.approx(ds.attrs["pressure"], rel=1e-12)
    assert abs(virial / params.target_pressure - 1) <= params.pressure_tolerance
    phi = np.pi * np.sum(ds["radius"].values ** 2) / area
    assert phi == pytest.approx(ds.attrs["packing_fraction"], rel=1e-12)
    assert 0.7 < phi < 0.9


def test_contacts_are_consistent_with_positions_and_net_forces(made):
    _, ds = made
    box = (ds.attrs["box_length_x"], ds.attrs["box_length_y"])
    pos, radius = ds["position"].values, ds["radius"].values
    assert np.all((pos >= 0) & (pos < np.array(box)))
    i, j = ds["contact_i"].values, ds["contact_j"].values
    assert np.all(i < j)
    pairs = PeriodicCell(box).overlapping_pairs(pos, radius)
    assert np.array_equal(pairs, np.stack([i, j], axis=1))
    d = PeriodicCell(box).minimum_image(pos[i] - pos[j])
    assert np.allclose(ds["branch"].values, d, rtol=0, atol=1e-12)
    overlap = radius[i] + radius[j] - np.linalg.norm(d, axis=1)
    assert np.allclose(ds["overlap"].values, overlap, rtol=0, atol=1e-12)
    assert np.all(overlap > 0)
    # the contact list sums to LAMMPS's own net forces (both are residuals ~ 1e-9 of F)
    force = ds["force"].values
    net = np.zeros((N, 2))
    np.add.at(net, i, force)
    np.add.at(net, j, -force)
    scale = np.mean(np.linalg.norm(force, axis=1))
    assert np.max(np.abs(net - ds["net_force"].values)) < 1e-10 * scale


def test_coulomb_limit_holds_on_every_contact(made):
    params, ds = made
    fn, ft = contact_force_components(ds)
    assert np.all(fn > 0)
    mu = ds.attrs["mu"]
    roundoff = 1e-13 * np.linalg.norm(ds["force"].values, axis=1)  # projection of the stored vector
    assert np.all(np.abs(ft) <= mu * fn + roundoff)
    if mu == 0:
        assert np.all(np.abs(ft) <= roundoff) and np.all(ds["tangential_displacement"].values == 0)
    else:
        assert np.any(np.abs(ft) > 1e-3 * fn)  # friction is really there


def test_same_seed_gives_the_same_packing_bitwise(tmp_path_factory, made):
    """Determinism: rerunning a condition with its seed reproduces the packing bit for bit."""
    params, ds = made
    _, again = packing(tmp_path_factory, "again", f"model={ds.attrs['model']}", f"mu={ds.attrs['mu']}",
                       f"protocol={ds.attrs['protocol']}", f"rolling={ds.attrs['engine_rolling']}")
    for name in ("position", "force", "tangential_displacement"):
        assert np.array_equal(ds[name].values, again[name].values), name


def test_the_protocol_only_compresses(made):
    """The cell is never expanded: along the kept stages the log strain only grows, every
    compression strains by > 0, and no kept relaxed jammed state lies above the target
    window before the final one; a rollback returns exactly to the state before its stage."""
    params, ds = made
    rows = read_trace(ds)
    kept = accepted_stages(ds)
    strains = [row.log_strain for row in kept]
    assert all(b >= a for a, b in zip(strains, strains[1:], strict=False))
    assert all(row.strain > 0 for row in rows if row.kind == "compress")
    upper = params.target_pressure * (1 + params.pressure_tolerance)
    jammed = [row for row in kept if row.kind == "relax" and row.pressure > params.jamming_pressure]
    assert jammed and all(row.pressure <= upper for row in jammed)
    assert ds.attrs["max_relaxed_pressure"] <= upper
    assert ds.attrs["jamming_packing_fraction"] == pytest.approx(jammed[0].packing_fraction)
    assert rows[-1].kind == "final" and rows[-1].pressure == pytest.approx(ds.attrs["pressure"], rel=1e-3)
    for i, row in enumerate(rows):
        if row.kind == "rollback":
            stage = max(j for j in range(i) if rows[j].kind == "compress")
            before = rows[stage]
            assert row.log_strain == pytest.approx(before.log_strain - before.strain, abs=1e-12)
            # the row reads the restored state (the one the stage started from), not the overshoot
            start = rows[stage - 1]
            assert row.packing_fraction == start.packing_fraction
            assert row.contacts == start.contacts
            # P to 1e-6: the damping forces in it were read at mid-step velocities there, full-step here
            assert row.pressure == pytest.approx(start.pressure, rel=1e-6, abs=1e-12)
    assert sum(row.md_steps for row in rows) == ds.attrs["md_steps"]
    assert packing_problems(ds) == []  # the checks every packing of a result passes (analysis.packing_checks)


def test_the_packing_checks_find_each_violation(made):
    """analysis.packing_checks on a good packing altered one way at a time."""
    _, ds = made

    def altered(change):
        bad = ds.copy(deep=True)
        change(bad)
        return " | ".join(packing_problems(bad))

    assert "max_torque_residual = 1e-06 > final_force_tolerance" in altered(
        lambda b: b.attrs.update(max_torque_residual=1e-6))
    assert "with F_n <= 0" in altered(lambda b: b["force"].values.__setitem__(0, -b["force"].values[0]))

    def push_sideways(b):
        n = b["branch"].values[0] / np.linalg.norm(b["branch"].values[0])
        b["force"].values[0] += 2.0 * np.linalg.norm(b["force"].values[0]) * np.array([-n[1], n[0]])

    assert "beyond the Coulomb bound" in altered(push_sideways)

    def expand(b):
        kept = [i for i, row in enumerate(read_trace(b)) if row.kind == "relax"]
        b["trace_log_strain"].values[kept[-1]] = b["trace_log_strain"].values[kept[0]] - 0.1

    assert "the cell was expanded" in altered(expand)


def test_stale_rollback_rows_finds_a_row_that_repeats_the_overshoot(made):
    """The engine's own check (analysis.packing_checks.stale_rollback_rows): none in a packing
    of the current engine; a rollback row holding the undone stage's relaxed state (what the
    engine wrote before the monitor fix) is found."""
    _, ds = made
    assert stale_rollback_rows(ds) == []
    rows = read_trace(ds)
    rollbacks = [i for i, row in enumerate(rows) if row.kind == "rollback"]
    if not rollbacks:
        pytest.skip("this packing reached its target without a rollback")
    stale = ds.copy(deep=True)
    for name in ("trace_packing_fraction", "trace_contacts"):
        stale[name].values[rollbacks[0]] = stale[name].values[rollbacks[0] - 1]
    assert stale_rollback_rows(stale) == [rollbacks[0]]


def test_friction_switch_restores_mu_below_the_target_then_compresses(made):
    params, ds = made
    rows = accepted_stages(ds)
    switches = [i for i, row in enumerate(rows) if row.kind == "switch"]
    if ds.attrs["protocol"] != "friction_switch":
        assert not switches and all(row.mu == ds.attrs["mu"] for row in rows)
        return
    (at,) = switches
    assert all(row.mu == 0 for row in rows[:at]) and all(row.mu == ds.attrs["mu"] for row in rows[at:])
    assert rows[at].pressure <= params.switch_pressure < params.target_pressure * (1 - params.pressure_tolerance)
    assert rows[at].pressure > params.jamming_pressure  # jammed, frictionless
    assert any(row.kind == "compress" for row in rows[at:])  # compressed on with friction
    assert ds.attrs["switch_packing_fraction"] == pytest.approx(rows[at].packing_fraction)


def test_the_dilute_structure_is_saved_along_the_compression(made):
    """One saved state per requested packing fraction: the first kept state at or above it
    (the start or a kept relaxation of the trace), unjammed (P = 0: the dilute phase),
    its phi the disks' area over its own cell, its mu the one in force then."""
    params, ds = made
    saved = read_structure(ds)
    assert [s.target_packing_fraction for s in saved] == list(params.structure_packing_fractions)
    area = np.pi * np.sum(ds["radius"].values ** 2)
    kept = [row for row in accepted_stages(ds) if row.kind == "relax"]
    for snapshot in saved:
        assert snapshot.packing_fraction >= snapshot.target_packing_fraction
        assert snapshot.packing_fraction == pytest.approx(area / (snapshot.box[0] * snapshot.box[1]), rel=1e-12)
        assert snapshot.pressure <= params.jamming_pressure
        assert snapshot.positions.shape == (N, 2)
        assert np.all((snapshot.positions >= 0) & (snapshot.positions < np.array(snapshot.box)))
        first = next((row for row in kept if row.packing_fraction >= snapshot.target_packing_fraction), None)
        if snapshot.log_strain > 0:  # a kept relaxation, not the start
            assert first.packing_fraction == pytest.approx(snapshot.packing_fraction, rel=1e-12)
            assert first.mu == snapshot.mu == (0.0 if params.protocol == "friction_switch" else params.mu)
    assert ds["structure_position"].dims == ("structure", "particle", "xy")


def test_a_rollback_restores_the_state_before_the_stage_bitwise():
    """Snapshot, compress and run (atoms move and wrap), restore: every position, velocity,
    spin, history and the cell come back bit for bit (on one rank)."""
    from engine.lammps_system import deform_and_run, read_state, restore_snapshot, take_snapshot
    from engine_helpers import lammps_with, law, random_overlapping_state

    lmp = lammps_with(random_overlapping_state(5), law("B", mu=0.5), timestep=1e-5)
    lmp.command("run 20")
    before, snapshot = read_state(lmp), take_snapshot(lmp)
    deform_and_run(lmp, 0.97, 300)
    moved = read_state(lmp)
    assert not np.array_equal(moved.positions, before.positions) and moved.box != before.box
    restore_snapshot(lmp, snapshot)
    after, again = read_state(lmp), take_snapshot(lmp)
    lmp.close()
    assert after.box == before.box
    for name in ("positions", "velocities", "omegas", "partners", "tangential_displacement"):
        assert np.array_equal(getattr(after, name), getattr(before, name)), name
    for name in ("positions", "images", "velocities", "omegas", "partners", "tangential_displacement"):
        assert np.array_equal(getattr(again, name), getattr(snapshot, name)), name
    assert again.box_low == snapshot.box_low and again.box_high == snapshot.box_high


def test_a_checkpoint_keeps_the_state_before_the_last_stage(tmp_path):
    """A resumed run can still undo its last stage: the snapshot comes back bit for bit."""
    from engine.checkpoint import Checkpoint, CheckpointError
    from engine.lammps_system import take_snapshot
    from engine_helpers import lammps_with, law, random_overlapping_state

    lmp = lammps_with(random_overlapping_state(7), law("A"), timestep=1e-5)
    lmp.command("run 10")
    snapshot = take_snapshot(lmp)
    checkpoint = Checkpoint(tmp_path / "ckpt", "abc", rank=0)
    checkpoint.write(lmp, {"cycle": 3}, (snapshot, {"cycle": 2}))
    lmp.close()
    progress, (loaded, saved) = checkpoint.load()
    assert progress == {"cycle": 3} and saved == {"cycle": 2}
    for name in ("positions", "images", "velocities", "omegas", "partners", "tangential_displacement"):
        assert np.array_equal(getattr(loaded, name), getattr(snapshot, name)), name
    assert loaded.box_low == snapshot.box_low and loaded.box_high == snapshot.box_high
    with pytest.raises(CheckpointError, match="written for other parameters"):
        Checkpoint(tmp_path / "ckpt", "other", rank=0).load()


def test_a_data_file_for_ovito_on_request(tmp_path):
    from engine.simulate import main

    data = tmp_path / "packing.data"
    assert main(["--n-particles", "32", "--seed", "1", "--out", str(tmp_path / "p.nc"), "--config", str(FAST),
                 "--write-data", str(data), "--quiet"]) == 0
    text = data.read_text()
    assert "32 atoms" in text and "Atoms # sphere" in text


def test_a_new_damping_replaces_the_old_one():
    """set_damping replaces the added drag (it does not add to it): two free disks (mass 1,
    no contact) then slow as v0 exp(-gamma t) and spin down as w0 exp(-gamma' t / I),
    I = R^2 / 2, at the new gamma and gamma' alone; the monitor's static force and torque
    (the drag left out) vanish."""
    from engine.lammps_system import define_monitors, read_monitor, read_state, set_damping
    from engine.state import DiskState
    from engine_helpers import lammps_with, law

    start = DiskState(positions=np.array([[2.0, 2.0], [6.0, 6.0]]), radii=np.array([0.35, 0.49]), box=(8.0, 8.0),
                      velocities=np.array([[1e-3, 0.0], [0.0, -2e-3]]), omegas=np.array([3e-3, -1e-3]))
    lmp = lammps_with(start, law("A"), timestep=1e-4)
    define_monitors(lmp, 1.0, 0.05)
    set_damping(lmp, 10.0, 0.3)
    lmp.command("run 2000")  # t = 0.2; the drag per step is first order in gamma dt = 1e-3
    end, monitor = read_state(lmp), read_monitor(lmp)
    lmp.close()
    t = 0.2
    np.testing.assert_allclose(end.velocities, start.velocities * np.exp(-10.0 * t), rtol=2e-3)
    inertia = 0.5 * start.radii**2
    np.testing.assert_allclose(end.omegas, start.omegas * np.exp(-0.3 * t / inertia), rtol=2e-3)
    # no contact: the net force is the drag alone, and the static force (drag left out) is
    # zero but for the half step between the drag's velocity and the one read (gamma dt / 2)
    speed = np.hypot(*end.velocities.T).max()
    assert monitor.max_force == pytest.approx(10.0 * speed, rel=2e-3)
    assert monitor.max_static_force < 1e-3 * monitor.max_force
    assert monitor.max_torque == pytest.approx(0.3 * np.abs(end.omegas).max(), rel=2e-3)
    assert monitor.max_static_torque < 1e-3 * monitor.max_torque


def test_the_final_relaxation_runs_at_final_damping(made):
    """The packing records final_damping, and its input deck (taken at the end) sets it
    after the compression's global damping."""
    params, ds = made
    assert params.final_damping != params.global_damping  # the test sees which one ran
    assert ds.attrs["engine_final_damping"] == params.final_damping
    drags = [float(line.split()[-1]) for line in ds.attrs["lammps_input"].splitlines()
             if line.startswith("fix hm_drag all viscous")]
    assert drags[0] == params.global_damping and drags[-1] == params.final_damping


def test_the_final_relaxation_runs_in_a_centred_cell(made):
    """Before its final relaxation the cell is moved to be centred on the origin
    (lammps_system.center_cell), after the compression's deformations: the deck moves
    the cell to bounds symmetric about 0, and the grains with it."""
    _, ds = made
    lines = ds.attrs["lammps_input"].splitlines()
    moves = [i for i, line in enumerate(lines) if line.startswith("displace_atoms all move")]
    finals = [i for i, line in enumerate(lines) if line.startswith("fix hm_drag all viscous")]
    assert moves and moves[0] < finals[1]
    # change_box all x final XLO XHI y final YLO YHI units box: symmetric about 0, sides kept
    words = lines[moves[0] - 1].split()
    assert words[0] == "change_box"
    xlo, xhi, ylo, yhi = (float(words[i]) for i in (4, 5, 8, 9))
    assert xlo == -xhi and ylo == -yhi and xhi > 0 and yhi > 0


def test_a_stage_too_small_to_land_in_the_window_stops_with_the_cause():
    """Rolling back a stage whose strain cap would fall below MIN_STAGE_STRAIN (a state
    whose final relaxation keeps failing inside the window) stops with a message naming
    final_damping, instead of halving the strain for ever."""
    from engine.lammps_system import refresh
    from engine.protocol import MIN_STAGE_STRAIN, JammingProtocol, ProtocolError
    from engine.runtime import start_lammps

    params = parameters_from_args(FAST, [])
    lmp = start_lammps()
    try:
        protocol = JammingProtocol(params, 16, 1, lmp, verbose=False)
        protocol._build()
        refresh(lmp)
        protocol._save_before_stage()
        reading = protocol._read()
        with pytest.raises(ProtocolError, match="final_damping"):
            protocol._roll_back(reading, tried=MIN_STAGE_STRAIN)
    finally:
        lmp.close()


def test_final_damping_changes_nothing_before_the_first_final_relaxation(tmp_path_factory):
    """Same seed, final_damping 10 against the compression's own damping: every stage up
    to the first final relaxation is the same bit for bit (the pairing the comparison of
    the two rests on), and both end in balanced packings."""
    _, damped = packing(tmp_path_factory, "final10", "final_damping=10.0")
    _, plain = packing(tmp_path_factory, "final5", "final_damping=5.0")  # = global_damping of FAST
    first = int(np.argmax(damped["trace_kind"].values == "final"))
    assert first > 0 and plain["trace_kind"].values[first] == "final"
    for name in ("trace_packing_fraction", "trace_pressure", "trace_md_steps", "trace_timestep", "trace_contacts"):
        assert np.array_equal(damped[name].values[:first], plain[name].values[:first]), name
    for ds in (damped, plain):
        assert max(ds.attrs["max_force_residual"], ds.attrs["max_torque_residual"]) <= 1e-8


def test_the_compression_goes_on_at_the_global_damping_after_a_failed_final(monkeypatch):
    """A final relaxation that gives no packing hands back the compression's damping; one
    that raises leaves LAMMPS alone (its error is the one to report)."""
    from engine import lammps_system
    from engine.protocol import JammingProtocol
    from engine.runtime import start_lammps

    params = parameters_from_args(FAST, [])
    lmp = start_lammps()
    try:
        protocol = JammingProtocol(params, 16, 1, lmp, verbose=False)
        protocol._build()
        calls = []
        monkeypatch.setattr(lammps_system, "set_damping", lambda _lmp, damping, spin: calls.append(damping))
        monkeypatch.setattr(protocol, "_relax_to_equilibrium", lambda: None)
        assert protocol._finish() is None
        assert calls == [params.final_damping, params.global_damping] and not protocol._static_residual
        calls.clear()

        def fail():
            raise RuntimeError("LAMMPS failed")

        monkeypatch.setattr(protocol, "_relax_to_equilibrium", fail)
        with pytest.raises(RuntimeError, match="LAMMPS failed"):
            protocol._finish()
        assert calls == [params.final_damping] and not protocol._static_residual
    finally:
        lmp.close()


def test_a_state_restored_into_the_window_gets_a_stage_before_another_final(monkeypatch):
    """After an unsettled final relaxation the protocol compresses on; when that stage
    overshoots and is undone, the restored state (in the window, the one that did not
    settle) gets another stage before any final relaxation (the run loop, on a stand-in
    for the stages: no MD)."""
    from engine.protocol import JammingProtocol
    from engine.runtime import start_lammps

    params = parameters_from_args(FAST, [])
    in_window = type("R", (), {"pressure": params.target_pressure})()
    lmp = start_lammps()
    try:
        protocol = JammingProtocol(params, 16, 1, lmp, verbose=False)
        calls = []

        def finish():
            calls.append("final")
            return None if calls.count("final") == 1 else "packing"

        def after_unsettled_final(fixed):  # compressed on, overshot, undone: back in the window
            calls.append("stage undone")
            protocol._stage_pending = True
            return in_window

        def next_cycle(reading, fixed):  # a stage kept in the window
            calls.append("stage kept")
            protocol._stage_pending = False
            return in_window

        monkeypatch.setattr(protocol, "_read", lambda: in_window)
        monkeypatch.setattr(protocol, "_save_structure", lambda reading: None)
        monkeypatch.setattr(protocol, "_finish", finish)
        monkeypatch.setattr(protocol, "_after_unsettled_final", after_unsettled_final)
        monkeypatch.setattr(protocol, "_next_cycle", next_cycle)
        assert protocol.run() == "packing"
        assert calls == ["final", "stage undone", "stage kept", "final"]
    finally:
        lmp.close()


def test_a_final_relaxation_gives_up_only_when_two_intervals_project_past_the_budget():
    """final_relaxation_is_hopeless on residual histories of known decay: the slow creep
    measured at N = 16000 (8 % per 50 time units) is hopeless after three rounds and not
    before; only the last two intervals count, over rounds of unequal length; a fast
    decay, a single slow interval (a transient), a projection within the margin or a
    residual already below the tolerance are not hopeless; a residual that grows twice is."""
    from engine.protocol import GIVE_UP_MARGIN
    from engine.protocol import final_relaxation_is_hopeless as hopeless

    creep = [(50.0, 2.62e-6), (100.0, 2.41e-6), (150.0, 2.21e-6)]
    assert not hopeless(creep[:2], 1e-8, 400.0)  # one interval only
    assert hopeless(creep, 1e-8, 350.0)
    # it needs ln(221) / 1.7e-3 ~ 3200 time units: within the margin of 3 x 1100, not hopeless
    assert GIVE_UP_MARGIN == 3.0
    assert not hopeless(creep, 1e-8, 1100.0) and hopeless(creep, 1e-8, 1000.0)
    # a fast start followed by two slow intervals: the last two decide
    slowing = [(10.0, 1e-3), (20.0, 1e-6), (70.0, 0.92e-6), (80.0, 0.9e-6)]
    assert hopeless(slowing, 1e-8, 350.0)
    # two slow intervals followed by a fast one (rounds of 50, then a short one of 5)
    quickening = [(50.0, 1e-5), (100.0, 0.95e-5), (150.0, 0.9e-5), (155.0, 1e-7)]
    assert not hopeless(quickening, 1e-8, 345.0)
    assert not hopeless([(50.0, 1e-4), (100.0, 1e-6), (150.0, 2e-8)], 1e-8, 350.0)  # fast
    assert not hopeless([(50.0, 1e-5), (100.0, 9.9e-6), (150.0, 1e-7)], 1e-8, 350.0)  # plateau, then falls
    assert not hopeless([(50.0, 1e-5), (100.0, 1e-7), (150.0, 0.99e-7)], 1e-8, 350.0)  # falls, then plateau
    assert hopeless([(50.0, 1e-6), (100.0, 2e-6), (150.0, 4e-6)], 1e-8, 1e6)  # grows
    assert not hopeless([(50.0, 1e-6), (100.0, 1e-6), (150.0, 5e-9)], 1e-8, 0.0)  # already there
    assert not hopeless([(50.0, 0.0), (100.0, 1e-6), (150.0, 1e-6)], 1e-8, 0.0)  # nothing to project from
    with pytest.raises(ValueError, match="intervals"):
        hopeless(creep, 1e-8, 350.0, intervals=0)


def test_the_protocol_gives_up_a_creeping_final_relaxation_after_three_rounds(monkeypatch):
    """The wiring of final_relaxation_is_hopeless into the final relaxation, on a stand-in
    for the MD (no LAMMPS run): rounds of max_relaxation_time whose exact residual falls
    8 % per round end after the third, with a message naming the residuals; the same
    creep with a budget that allows it runs on; a residual at the tolerance succeeds."""
    import engine.protocol as protocol_module
    from engine.protocol import JammingProtocol

    params = parameters_from_args(FAST, ["max_relaxation_time=50", "max_final_relaxation_time=500"])
    protocol = JammingProtocol.__new__(JammingProtocol)
    protocol.params, protocol._final_failure = params, ""
    residuals = iter([2.62e-6 * 0.92 ** k for k in range(20)])
    calls = []

    class Static:
        def __init__(self, residual):
            self.max_force_residual, self.max_torque_residual = 0.5 * residual, residual

    def fake_relax(target, budget, fixed):
        calls.append(budget)
        return type("R", (), {"residual": 1.0, "pressure": params.target_pressure})(), 1000, budget

    monkeypatch.setattr(protocol, "_relax", fake_relax, raising=False)
    monkeypatch.setattr(protocol, "_at_rest_or_balanced", lambda reading, target: False, raising=False)
    monkeypatch.setattr(protocol, "_record", lambda *args: None, raising=False)
    monkeypatch.setattr(protocol, "_within_target", lambda reading: True, raising=False)
    monkeypatch.setattr(protocol, "_count_wall_time", lambda: None, raising=False)
    checkpoints = []  # the rounds recorded at each checkpoint
    monkeypatch.setattr(protocol, "_write_checkpoint",
                        lambda: checkpoints.append([r for _, r in protocol.progress.final_rounds]), raising=False)
    protocol.progress = Progress(mu_now=1.0)
    protocol.lmp = None
    monkeypatch.setattr(protocol_module, "measure_static_packing", lambda lmp, law: Static(next(residuals)))
    assert protocol._relax_to_equilibrium() is None
    assert calls == [50.0, 50.0, 50.0]
    # a checkpoint after each round that goes on, none after the one that gives up
    assert checkpoints == [[2.62e-6], [2.62e-6, 2.62e-6 * 0.92]]
    assert protocol.progress.final_rounds == []
    assert protocol._final_failure.startswith("gave up after 150 of max_final_relaxation_time = 500")
    assert "2.62e-06, 2.41e-06, 2.22e-06" in protocol._final_failure

    params = parameters_from_args(FAST, ["max_relaxation_time=50", "max_final_relaxation_time=1e5"])
    protocol.params, calls[:] = params, []
    residuals = iter([2.62e-6 * 0.92 ** k for k in range(200)])
    monkeypatch.setattr(protocol_module, "measure_static_packing", lambda lmp, law: Static(next(residuals)))
    monkeypatch.setattr(protocol_module, "packing_result", lambda static, *args: "settled")
    monkeypatch.setattr(protocol_module.system, "lammps_version", lambda lmp: "", raising=True)
    monkeypatch.setattr(protocol_module.system, "input_deck", lambda lmp: "", raising=True)
    assert protocol._relax_to_equilibrium() == "settled"
    assert len(calls) == 1 + int(np.ceil(np.log(1e-8 / 2.62e-6) / np.log(0.92)))
