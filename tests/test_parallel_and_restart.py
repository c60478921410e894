"""The history survives MPI decomposition, restart files and a killed protocol run."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from engine.cell import PeriodicCell
from engine.checkpoint import Checkpoint
from engine.code_digest import engine_code_digest
from engine.lammps_system import (
    center_cell,
    read_forces,
    read_state,
    restore_snapshot,
    restore_system,
    take_snapshot,
    translate_cell,
)
from engine.runtime import start_lammps
from engine_helpers import TEST_CHECKS, lammps_with, law, random_overlapping_state, simulate_on_two_ranks
from formats.packing import read_packing

TESTS = Path(__file__).resolve().parent
MPIEXEC = Path(sys.prefix) / "bin" / "mpiexec"


def run_on_ranks(nprocs: int, out: Path) -> dict:
    subprocess.run([str(MPIEXEC), "-n", str(nprocs), sys.executable, str(TESTS / "mpi_trajectory.py"), str(out)],
                   check=True, cwd=TESTS, timeout=300)
    return dict(np.load(out))


def shear_by_pair(result: dict) -> dict[tuple[int, int], float]:
    """Delta^(t) of every stored (grain, partner) entry, keyed by the 0-based pair."""
    return {(i, int(p) - 1): float(result["shear"][i, k])
            for i in range(len(result["partners"])) for k, p in enumerate(result["partners"][i]) if p > 0}


@pytest.mark.slow  # MPI ranks in subprocesses
def test_one_rank_and_two_ranks_give_the_same_forces(tmp_path):
    one = run_on_ranks(1, tmp_path / "one.npz")
    two = run_on_ranks(2, tmp_path / "two.npz")
    assert int(one["nprocs"]) == 1 and int(two["nprocs"]) == 2
    scale = np.max(np.abs(one["force"]))
    assert np.max(np.abs(one["force"] - two["force"])) < 1e-12 * scale
    assert np.max(np.abs(one["torque"] - two["torque"])) < 1e-12 * np.max(np.abs(one["torque"]))
    histories_one, histories_two = shear_by_pair(one), shear_by_pair(two)
    assert histories_one.keys() == histories_two.keys() and len(histories_one) > 100
    difference = max(abs(histories_one[key] - histories_two[key]) for key in histories_one)
    assert difference < 1e-12 * np.max(np.abs(one["shear"]))


def test_restart_file_continues_identically(tmp_path):
    state = random_overlapping_state(seed=8, history_scale=0.01)
    state.velocities *= 0.1
    contact_law = law("A", mu=0.5)
    restart = tmp_path / "state.restart"

    lmp = lammps_with(state, contact_law, timestep=1e-5)
    lmp.command("run 150")
    lmp.command(f"write_restart {restart}")
    lmp.command("run 150")
    straight = read_state(lmp), read_forces(lmp)
    lmp.close()

    lmp = start_lammps()
    restore_system(lmp, restart, contact_law, TEST_CHECKS, 1e-5)
    before = read_state(lmp)
    assert np.any(before.tangential_displacement != 0)  # the histories came back from the restart file
    lmp.command("run 150")
    resumed = read_state(lmp), read_forces(lmp)
    lmp.close()

    pairs = PeriodicCell(straight[0].box).overlapping_pairs(straight[0].positions, straight[0].radii)
    assert np.allclose(resumed[0].positions, straight[0].positions, rtol=0, atol=1e-13)
    history = [run[0].pair_tangential_displacement(pairs) for run in (resumed, straight)]
    assert np.max(np.abs(history[0] - history[1])) < 1e-14
    assert np.max(np.abs(resumed[1][0] - straight[1][0])) < 1e-11 * np.max(np.abs(straight[1][0]))
    assert np.max(np.abs(resumed[1][1] - straight[1][1])) < 1e-11 * np.max(np.abs(straight[1][1]))


@pytest.mark.slow  # MPI ranks in subprocesses
def test_killed_protocol_resumes_from_its_checkpoint(tmp_path):
    out, ckpt = tmp_path / "packing.nc", tmp_path / "ckpt"
    command = [sys.executable, "-m", "engine.simulate", "--n-particles", "64", "--seed", "5", "--out", str(out),
               "--config", str(TESTS / "fast_engine.yaml"), "--checkpoint-dir", str(ckpt)]
    first = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    deadline = time.time() + 120
    while not (ckpt / "protocol.json").exists() and time.time() < deadline:
        time.sleep(0.05)
    time.sleep(0.5)  # let it run a little past the checkpoint
    first.send_signal(signal.SIGKILL)
    first.wait()
    assert (ckpt / "protocol.json").exists() and not out.exists()
    # as if the checkpoint had been written by other engine code: the file will name both
    saved = json.loads((ckpt / "protocol.json").read_text())
    assert saved["progress"]["code_digests"] == [engine_code_digest()]
    saved["progress"]["code_digests"] = ["0123456789abcdef"]
    (ckpt / "protocol.json").write_text(json.dumps(saved))

    second = subprocess.run(command, capture_output=True, text=True, timeout=300, env=os.environ)
    assert second.returncode == 0, second.stderr
    assert "resumed from checkpoint at cycle" in second.stdout
    assert out.exists() and not ckpt.exists()
    ds = read_packing(out)
    assert ds.attrs["max_force_residual"] <= 1e-8
    assert abs(ds.attrs["pressure"] / ds.attrs["target_pressure"] - 1) <= 0.05
    assert ds.attrs["engine_code_digest"] == f"0123456789abcdef+{engine_code_digest()}"

    # the same run without interruption gives the same packing, bit for bit: a resumed
    # run restarts from the checkpoint of a finished cycle, and every cycle starts its
    # LAMMPS run afresh (neighbour lists rebuilt) in both cases
    straight = tmp_path / "straight.nc"
    uninterrupted = [straight if part == str(out) else part for part in command]
    uninterrupted[uninterrupted.index(str(ckpt))] = str(tmp_path / "ckpt_straight")
    subprocess.run([str(part) for part in uninterrupted], check=True, capture_output=True, timeout=300)
    reference = read_packing(straight)
    for name in ("position", "force", "tangential_displacement", "net_force", "structure_position",
                 "structure_packing_fraction"):
        assert np.array_equal(ds[name].values, reference[name].values), name


class _SessionEnded(Exception):
    """Stands in for the end of a session: the run stops right after a checkpoint."""


def test_a_run_stopped_in_its_final_relaxation_goes_on_with_its_next_round(tmp_path, monkeypatch, capsys):
    """A checkpoint is written after every unsettled round of the final relaxation: a run
    stopped there resumes with the next round (not from its last compression cycle, which
    would repeat the rounds done), with the rounds, time and monitor target it had, and
    gives the packing of a run that wrote no checkpoint at all, bit for bit (each round
    starts at rest, from the state the exact check stopped)."""
    from engine.protocol import JammingProtocol
    from engine.simulate import make_packing, parameters_from_args

    # rounds of one time unit: this packing's final relaxation takes several
    params = parameters_from_args(TESTS / "fast_engine.yaml", ["max_relaxation_time=1.0"])
    straight = tmp_path / "straight.nc"
    make_packing(params, 64, 2, straight, checkpoint_dir=None, verbose=False)
    reference = read_packing(straight)
    kinds = list(reference["trace_kind"].values)
    assert kinds[-3:] == ["final"] * 3  # at least two unsettled rounds before the one that settled

    write = Checkpoint.write
    rounds_written = []

    def write_then_stop(self, lmp, progress, before_stage=None):
        write(self, lmp, progress, before_stage)
        if progress["final_rounds"]:
            rounds_written.append(len(progress["final_rounds"]))
            if len(progress["final_rounds"]) == 2:
                raise _SessionEnded

    out, ckpt = tmp_path / "resumed.nc", tmp_path / "ckpt"
    monkeypatch.setattr(Checkpoint, "write", write_then_stop)
    with pytest.raises(_SessionEnded):
        make_packing(params, 64, 2, out, checkpoint_dir=ckpt, verbose=False)
    monkeypatch.undo()
    assert rounds_written == [1, 2] and not out.exists()
    saved = json.loads((ckpt / "protocol.json").read_text())["progress"]
    assert saved["final_monitor_target"] > 0 and saved["trace"][-1]["kind"] == "final"

    capsys.readouterr()
    final_rounds, went_on_with = JammingProtocol._final_rounds, []

    def spy(self, rounds, monitor_target):
        went_on_with.append((list(rounds), monitor_target))
        return final_rounds(self, rounds, monitor_target)

    monkeypatch.setattr(JammingProtocol, "_final_rounds", spy)
    make_packing(params, 64, 2, out, checkpoint_dir=ckpt, verbose=True)
    assert "in its final relaxation after 2 round(s)" in capsys.readouterr().out
    rounds = [tuple(row) for row in saved["final_rounds"]]
    assert went_on_with[0] == (rounds, saved["final_monitor_target"]) and rounds[-1][0] >= 2.0
    assert not ckpt.exists()
    resumed = read_packing(out)
    assert list(resumed["trace_kind"].values) == kinds  # no round repeated, none skipped
    for name in ("position", "force", "tangential_displacement", "net_force", "trace_md_steps", "trace_residual",
                 "trace_timestep"):
        assert np.array_equal(resumed[name].values, reference[name].values), name
    assert resumed.attrs["md_steps"] == reference.attrs["md_steps"]


def test_a_run_resumed_in_its_final_relaxation_goes_on_with_it_wherever_its_pressure_reads(monkeypatch):
    """The run loop takes a resumed final relaxation straight back to its rounds: the
    reading of the state restored at rest (its contacts' damping forces gone) is not asked
    again whether it lies in the target window, which the round before it answered."""
    import engine.protocol as protocol_module
    from engine.protocol import JammingProtocol
    from engine.simulate import parameters_from_args

    protocol = JammingProtocol.__new__(JammingProtocol)
    protocol.params, protocol.checkpoint, protocol.lmp = parameters_from_args(TESTS / "fast_engine.yaml", []), None, None
    protocol._stage_pending = False
    protocol.progress = type("P", (), {"final_rounds": [[1.0, 1e-6]], "switched": True})()
    for name, stand_in in {"_build": lambda: None, "_read": lambda: None, "_save_structure": lambda reading: None,
                           "_within_target": lambda reading: False, "_finish": lambda: "packing"}.items():
        monkeypatch.setattr(protocol, name, stand_in, raising=False)

    def no_cycle(reading, fixed):
        raise AssertionError("a compression cycle before the resumed final relaxation")

    monkeypatch.setattr(protocol, "_next_cycle", no_cycle, raising=False)
    monkeypatch.setattr(protocol_module.system, "refresh", lambda lmp: None)
    assert protocol.run() == "packing"


def test_a_checkpoint_of_newer_code_is_refused_by_name(tmp_path):
    """Progress this code does not know (a field added later) is refused with a message
    naming it, not a traceback from deep in the resume."""
    from engine.checkpoint import CheckpointError

    checkpoint = Checkpoint(tmp_path, "fingerprint", rank=0)
    checkpoint.restart_file.write_bytes(b"")
    checkpoint.progress_file.write_text(json.dumps({"fingerprint": "fingerprint", "before_stage": None,
                                                    "progress": {"cycle": 3, "a_later_field": 1}}))
    with pytest.raises(CheckpointError, match=r"does not know \(a_later_field\): it was written by newer code"):
        checkpoint.load()
    checkpoint.progress_file.write_text(json.dumps({"fingerprint": "fingerprint", "before_stage": None,
                                                    "progress": {"cycle": 3}}))
    assert checkpoint.load() == ({"cycle": 3}, None)  # an older checkpoint's fields: the rest take defaults


def test_a_final_relaxation_that_ends_leaves_no_rounds_for_the_next_checkpoint(monkeypatch):
    """Settled or given up, the final relaxation clears its rounds from the progress: the
    next checkpoint, of a compression cycle, must not resume into it.  It starts from the
    rounds the progress holds (a resumed run's)."""
    from engine.protocol import JammingProtocol
    from engine.simulate import parameters_from_args

    params = parameters_from_args(TESTS / "fast_engine.yaml", [])
    lmp = start_lammps()
    try:
        protocol = JammingProtocol(params, 16, 1, lmp, verbose=False)
        protocol.progress.final_rounds, protocol.progress.final_monitor_target = [[2.5, 1e-3], [5.0, 4e-4]], 3e-10
        calls = []
        monkeypatch.setattr(protocol, "_final_rounds", lambda *args: calls.append(args))
        assert protocol._relax_to_equilibrium() is None
        assert calls == [([(2.5, 1e-3), (5.0, 4e-4)], 3e-10)]
        assert protocol.progress.final_rounds == [] and protocol.progress.final_monitor_target == 0.0
        calls.clear()
        assert protocol._relax_to_equilibrium() is None  # a fresh one: no rounds, the first target
        assert calls == [([], 0.3 * params.final_force_tolerance)]
    finally:
        lmp.close()


def test_history_survives_neighbour_list_rebuilds_and_atom_sorting():
    """Rebuilding the neighbour list (and sorting atoms) every step changes nothing."""
    def run(every_step: bool):
        state = random_overlapping_state(seed=9, history_scale=0.01)
        state.velocities *= 0.2
        lmp = lammps_with(state, law("B", mu=0.5), timestep=1e-5)
        if every_step:
            lmp.command("neigh_modify every 1 delay 0 check no")
            lmp.command("atom_modify sort 1 0.5")
        lmp.command("run 300")
        result = read_forces(lmp)[0], read_state(lmp)
        lmp.close()
        return result

    (f_default, s_default), (f_rebuilt, s_rebuilt) = run(False), run(True)
    assert np.max(np.abs(f_default - f_rebuilt)) < 1e-11 * np.max(np.abs(f_default))
    pairs = PeriodicCell(s_default.box).overlapping_pairs(s_default.positions, s_default.radii)
    history = [state.pair_tangential_displacement(pairs) for state in (s_default, s_rebuilt)]
    assert np.max(np.abs(history[0] - history[1])) < 1e-13


def _forces_after_restart(restart: Path, contact_law, centre: bool):
    lmp = start_lammps()
    restore_system(lmp, restart, contact_law, TEST_CHECKS, 1e-5)
    if centre:
        center_cell(lmp)  # straight after read_restart: the hardest case for change_box
    lmp.command("run 0 post no")
    box = lmp.extract_box()[:2]
    result = read_state(lmp), read_forces(lmp), box
    lmp.close()
    return result


def test_centring_the_cell_translates_it_and_changes_no_force(tmp_path):
    """center_cell (the start of the final relaxation) moves cell and grains together:
    the cell ends exactly centred on the origin with its sides kept, every position
    relative to the cell, force, torque and history is the same to roundoff, it works
    straight after read_restart, and a second call moves nothing."""
    state = random_overlapping_state(seed=4, history_scale=0.01)
    contact_law = law("A", mu=0.5)
    restart = tmp_path / "state.restart"
    lmp = lammps_with(state, contact_law)
    lmp.command("run 50")
    translate_cell(lmp, (3.1, -2.3))  # a centre that is not half a period from the origin
    lmp.command(f"write_restart {restart}")
    lmp.close()
    plain_state, (plain_f, plain_t), plain_box = _forces_after_restart(restart, contact_law, centre=False)
    moved_state, (moved_f, moved_t), moved_box = _forces_after_restart(restart, contact_law, centre=True)

    for axis in (0, 1):
        assert abs(0.5 * (plain_box[0][axis] + plain_box[1][axis]) - (3.1, -2.3)[axis]) < 1e-12
        assert moved_box[0][axis] == -moved_box[1][axis]
        assert abs((moved_box[1][axis] - moved_box[0][axis]) - (plain_box[1][axis] - plain_box[0][axis])) < 1e-13
    # read_state wraps into [0, L) from the cell's corner, which moved with the grains
    shift = np.mod(plain_state.positions - moved_state.positions + 0.5 * np.array(plain_state.box),
                   plain_state.box) - 0.5 * np.array(plain_state.box)
    assert np.max(np.abs(shift)) < 1e-13
    assert np.max(np.abs(moved_f - plain_f)) < 1e-10 * np.max(np.abs(plain_f))
    assert np.max(np.abs(moved_t - plain_t)) < 1e-10 * np.max(np.abs(plain_t))
    pairs = PeriodicCell(plain_state.box).overlapping_pairs(plain_state.positions, plain_state.radii)
    assert len(pairs) > 50
    assert np.array_equal(moved_state.pair_tangential_displacement(pairs),
                          plain_state.pair_tangential_displacement(pairs))
    assert np.array_equal(moved_state.velocities, plain_state.velocities)

    lmp = start_lammps()
    restore_system(lmp, restart, contact_law, TEST_CHECKS, 1e-5)
    center_cell(lmp)
    once = take_snapshot(lmp)
    center_cell(lmp)
    twice = take_snapshot(lmp)
    lmp.close()
    assert np.array_equal(once.positions, twice.positions) and once.box_low == twice.box_low


def test_a_rollback_across_the_centring_restores_the_state_before_it(tmp_path):
    """A stage undone after a final relaxation centred the cell: restore_snapshot restores
    the snapshot bit for bit.  (It first carries the grains back to the snapshot's frame,
    which matters only where a rank's sub-domain is narrower than that jump, not on the
    one rank here.)"""
    state = random_overlapping_state(seed=7, history_scale=0.01)
    lmp = lammps_with(state, law("A", mu=0.5))
    lmp.command("run 20")
    before = take_snapshot(lmp)
    center_cell(lmp)
    lmp.command("run 20")
    restore_snapshot(lmp, before)
    restored = take_snapshot(lmp)
    lmp.close()
    for name in ("positions", "images", "velocities", "omegas", "partners", "tangential_displacement"):
        assert np.array_equal(getattr(restored, name), getattr(before, name)), name
    assert restored.box_low == before.box_low and restored.box_high == before.box_high


def test_a_resumed_run_can_undo_the_stage_before_its_checkpoint(tmp_path):
    """The snapshot before the last stage comes back from before_stage.npz with its cell
    bounds as floats (LAMMPS commands take their repr), and restores the state bit for
    bit after a resume."""
    state = random_overlapping_state(seed=6, history_scale=0.01)
    contact_law = law("A", mu=0.5)
    lmp = lammps_with(state, contact_law)
    lmp.command("run 20")
    before = take_snapshot(lmp)
    lmp.command("run 20")
    checkpoint = Checkpoint(tmp_path / "ckpt", "fingerprint", rank=0)
    checkpoint.write(lmp, {"cycle": 1}, before_stage=(before, {"cycle": 0}))
    lmp.close()

    _, (snapshot, _) = checkpoint.load()
    assert all(type(value) is float for value in snapshot.box_low + snapshot.box_high)
    lmp = start_lammps()
    restore_system(lmp, checkpoint.restart_file, contact_law, TEST_CHECKS, 1e-5)
    lmp.command("run 5")
    restore_snapshot(lmp, snapshot)
    restored = take_snapshot(lmp)
    lmp.close()
    for name in ("positions", "velocities", "omegas", "partners", "tangential_displacement"):
        assert np.array_equal(getattr(restored, name), getattr(before, name)), name
    assert restored.box_low == before.box_low and restored.box_high == before.box_high



# rank 0's write of the packing made 2 s slower than the other rank takes to leave
SLOW_WRITE = """
import time
import formats.netcdf

write = formats.netcdf.write_atomically
formats.netcdf.write_atomically = lambda *args, **kwargs: (time.sleep(2.0), write(*args, **kwargs))[1]
"""


@pytest.mark.slow  # MPI ranks in subprocesses
def test_no_rank_leaves_before_rank_zero_has_written_the_packing(tmp_path):
    # Without finalize_mpi at the end of a successful run, MPICH's launcher kills rank 0 as
    # soon as rank 1 exits: the packing is never written, and mpiexec still exits 0.
    out = tmp_path / "packing.nc"
    run = simulate_on_two_ranks(out, SLOW_WRITE)
    assert run.returncode == 0, run.stdout + run.stderr
    assert read_packing(out).attrs["n_particles"] == 64


# rank 0 alone fails as the protocol starts, while rank 1 runs on into the protocol's
# collectives and waits there for it
FAILING_ON_RANK_ZERO = """
import os
import engine.protocol

run = engine.protocol.JammingProtocol.run

def fail_on_rank_zero(self):
    if os.environ.get("PMI_RANK") == "0":
        raise ValueError("rank 0 fails here (test)")
    return run(self)

engine.protocol.JammingProtocol.run = fail_on_rank_zero
"""


@pytest.mark.slow  # MPI ranks in subprocesses
def test_a_rank_that_fails_alone_ends_the_run(tmp_path):
    # the failing rank must not finalize (it would wait there for rank 1, which waits for it
    # in a collective): it aborts, the run ends at once, non-zero, with the error named
    out = tmp_path / "p.nc"
    run = simulate_on_two_ranks(out, FAILING_ON_RANK_ZERO, timeout=120)
    assert run.returncode != 0 and "rank 0 fails here (test)" in run.stderr
    assert not out.exists()


def test_a_checkpoint_write_stopped_at_any_point_leaves_the_one_before_whole(tmp_path, monkeypatch):
    """Each write is a generation of its own, named by the progress file that is renamed into
    place last: a write stopped after its restart file (or its snapshot) is in place, or just
    before its progress file is, still leaves the previous checkpoint, whose restart reads
    back bit for bit; one stopped after its progress file is in place (before the previous
    generation is removed) leaves the new one."""
    import engine.checkpoint as checkpoint_module

    lmp = lammps_with(random_overlapping_state(8), law("A"), timestep=1e-5)
    lmp.command("run 10")
    first = take_snapshot(lmp)
    checkpoint = Checkpoint(tmp_path / "ckpt", "fingerprint", rank=0)
    checkpoint.write(lmp, {"cycle": 1}, (first, {"cycle": 0}))
    lmp.command("run 10")
    real_replace = os.replace

    def stop_at(name: str, before: bool):
        def replace_then_stop(src, dst):
            if Path(dst).name == name and before:
                raise KeyboardInterrupt  # the run is killed here
            real_replace(src, dst)
            if Path(dst).name == name:
                raise KeyboardInterrupt
        return replace_then_stop

    for name, before in (("state-2.restart", False), ("before_stage-2.npz", False), ("protocol.json", True)):
        monkeypatch.setattr(checkpoint_module.os, "replace", stop_at(name, before))
        writer = Checkpoint(tmp_path / "ckpt", "fingerprint", rank=0)
        writer.load()
        with pytest.raises(KeyboardInterrupt):
            writer.write(lmp, {"cycle": 2}, (take_snapshot(lmp), {"cycle": 1}))
        monkeypatch.setattr(checkpoint_module.os, "replace", real_replace)

        reader = Checkpoint(tmp_path / "ckpt", "fingerprint", rank=0)
        progress, (snapshot, before) = reader.load()
        assert progress == {"cycle": 1} and before == {"cycle": 0}
        assert reader.restart_file.name == "state-1.restart" and reader.generation == 1
        assert np.array_equal(snapshot.positions, first.positions)
    lmp.close()

    lmp = start_lammps()
    restore_system(lmp, reader.restart_file, law("A"), TEST_CHECKS, 1e-5)
    assert np.array_equal(read_state(lmp).positions[:, :2], first.positions[:, :2])
    # the next whole write replaces the generation before, and leaves no other file behind
    reader.write(lmp, {"cycle": 2})
    assert sorted(p.name for p in (tmp_path / "ckpt").iterdir()) == ["protocol.json", "state-2.restart"]
    assert Checkpoint(tmp_path / "ckpt", "fingerprint", rank=0).load() == ({"cycle": 2}, None)
    # stopped once its progress file is in place: the new generation stands
    monkeypatch.setattr(checkpoint_module.os, "replace", stop_at("protocol.json", before=False))
    with pytest.raises(KeyboardInterrupt):
        reader.write(lmp, {"cycle": 3})
    monkeypatch.setattr(checkpoint_module.os, "replace", real_replace)
    lmp.close()
    last = Checkpoint(tmp_path / "ckpt", "fingerprint", rank=0)
    assert last.load() == ({"cycle": 3}, None) and last.restart_file.name == "state-3.restart"


def test_a_checkpoint_of_earlier_code_is_resumed_and_its_files_replaced(tmp_path):
    """Earlier code wrote fixed names (state.restart, before_stage.npz) and no names in the
    progress: such a checkpoint loads, and the next write leaves only the new generation."""
    lmp = lammps_with(random_overlapping_state(9), law("A"), timestep=1e-5)
    lmp.command("run 10")
    snapshot = take_snapshot(lmp)
    folder = tmp_path / "ckpt"
    folder.mkdir()
    lmp.command(f"write_restart {folder / 'state.restart'}")
    np.savez(folder / "before_stage.npz", **{name: np.asarray(getattr(snapshot, name))
                                             for name in snapshot.__dataclass_fields__})
    (folder / "protocol.json").write_text(json.dumps({"fingerprint": "f", "progress": {"cycle": 4},
                                                      "before_stage": {"cycle": 3}}))
    checkpoint = Checkpoint(folder, "f", rank=0)
    progress, (loaded, before) = checkpoint.load()
    assert progress == {"cycle": 4} and before == {"cycle": 3} and checkpoint.restart_file.name == "state.restart"
    assert np.array_equal(loaded.positions, snapshot.positions)
    checkpoint.write(lmp, {"cycle": 5}, (snapshot, {"cycle": 4}))
    lmp.close()
    assert sorted(p.name for p in folder.iterdir()) == ["before_stage-1.npz", "protocol.json", "state-1.restart"]


def test_a_checkpoint_missing_a_file_it_names_is_refused_by_name(tmp_path):
    from engine.checkpoint import CheckpointError

    lmp = lammps_with(random_overlapping_state(10), law("A"), timestep=1e-5)
    checkpoint = Checkpoint(tmp_path / "ckpt", "f", rank=0)
    checkpoint.write(lmp, {"cycle": 1})
    lmp.close()
    (tmp_path / "ckpt" / "state-1.restart").unlink()
    with pytest.raises(CheckpointError, match=r"names state-1.restart, which is missing"):
        Checkpoint(tmp_path / "ckpt", "f", rank=0).load()
