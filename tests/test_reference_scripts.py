"""The reference run's helper scripts (scripts/commit_reference.sh, scripts/restore_benchmark_runs.sh,
scripts/in_flight_checkpoints.py): finished packings and long-sweep records are committed under
results/reference/, and the records come back to results/benchmarks/runs/ from a fresh clone;
checkpoints of packings in flight are committed, come back from a fresh clone, and are dropped
when their packing is finished."""

import importlib.util
import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = ("commit_reference.sh", "restore_benchmark_runs.sh", "in_flight_checkpoints.py")


def git(repo: Path, *args: str) -> str:
    return subprocess.run(["git", "-C", str(repo), *args], check=True, capture_output=True, text=True).stdout


def make_repo(tmp_path: Path) -> Path:
    repo = tmp_path / "repo"
    (repo / "scripts").mkdir(parents=True)
    for name in SCRIPTS:
        shutil.copy(ROOT / "scripts" / name, repo / "scripts" / name)
    git(repo, "init", "-q")
    git(repo, "config", "user.email", "t@example.org")
    git(repo, "config", "user.name", "t")
    git(repo, "add", "scripts")
    git(repo, "commit", "-q", "-m", "scripts")
    return repo


def write(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


def test_commit_then_restore_round_trip(tmp_path):
    repo = make_repo(tmp_path)
    runs = repo / "results/benchmarks/runs"
    write(repo / "results/reference/packings/frictional_A/N64/seed1.nc", "packing")
    write(repo / "results/reference/packings/frictional_A/N64/.seed2.nc.tmp", "in flight")
    for sweep in ("rate/x3", "rate_N2048/paper", "timestep_control_N512/adaptive"):
        write(runs / sweep / "seed1.spectrum.nc", f"spectrum {sweep}")
        write(runs / sweep / "seed1.json", f"record {sweep}")
    write(runs / "timestep/dt1.0e-04/seed1.json", "a short sweep: not kept")
    write(runs / "rate/x10/seed2.spectrum.nc", "spectrum without its record: in flight")
    write(repo / "results/benchmarks/paper_scale.csv", "wall_s\n2301\n")

    subprocess.run(["bash", "scripts/commit_reference.sh", "once"], cwd=repo, check=True, capture_output=True)
    committed = set(git(repo, "ls-files", "results").split())
    kept = "results/reference/benchmark_runs"
    assert committed == {
        "results/reference/packings/frictional_A/N64/seed1.nc",
        *(f"{kept}/{sweep}/seed1.{ext}" for sweep in ("rate/x3", "rate_N2048/paper", "timestep_control_N512/adaptive")
          for ext in ("json", "spectrum.nc")),
        f"{kept}/paper_scale.csv",
    }
    assert git(repo, "status", "--porcelain", "--", "results/reference/benchmark_runs") == ""

    shutil.rmtree(repo / "results/benchmarks")  # a fresh clone
    out = subprocess.run(["bash", "scripts/restore_benchmark_runs.sh"], cwd=repo, check=True,
                         capture_output=True, text=True).stdout
    assert "restored 3 record(s)" in out  # the timing table is a record, not a sweep's point
    assert not (repo / "results/benchmarks/paper_scale.csv").exists()
    assert (runs / "timestep_control_N512/adaptive/seed1.json").read_text() == "record timestep_control_N512/adaptive"
    assert (runs / "rate_N2048/paper/seed1.spectrum.nc").read_text() == "spectrum rate_N2048/paper"

    # a record made again replaces its committed copy at the next pass
    write(runs / "rate/x3/seed1.json", "record x3, made again")
    subprocess.run(["bash", "scripts/commit_reference.sh", "once"], cwd=repo, check=True, capture_output=True)
    assert git(repo, "show", f"HEAD:{kept}/rate/x3/seed1.json") == "record x3, made again"


def test_restore_keeps_records_already_there(tmp_path):
    repo = make_repo(tmp_path)
    write(repo / "results/reference/benchmark_runs/rate/x3/seed1.json", "committed")
    write(repo / "results/benchmarks/runs/rate/x3/seed1.json", "newer, local")
    write(repo / "results/reference/benchmark_runs/rate/x3/seed2.json", "committed too")
    out = subprocess.run(["bash", "scripts/restore_benchmark_runs.sh"], cwd=repo, check=True, capture_output=True,
                         text=True).stdout
    assert (repo / "results/benchmarks/runs/rate/x3/seed1.json").read_text() == "newer, local"
    assert "restored 1 record(s)" in out  # the one that was missing


CKPT = "results/reference/checkpoints/frictionless/N16000/seed4"
COPY = "results/reference/in_flight/frictionless/N16000/seed4.tar.xz"
PACKING = "results/reference/packings/frictionless/N16000/seed4.nc"


def write_checkpoint(folder: Path, md_steps: int, fingerprint: str = "f", generation: int = 1) -> dict[str, bytes]:
    """A checkpoint as engine.checkpoint writes it: the generation's restart and snapshot,
    then the progress file that names them."""
    restart, snapshot = f"state-{generation}.restart", f"before_stage-{generation}.npz"
    files = {restart: os.urandom(4096), snapshot: os.urandom(2048),
             "protocol.json": json.dumps({"fingerprint": fingerprint, "progress": {"md_steps": md_steps},
                                          "generation": generation,
                                          "files": {"restart": restart, "before_stage": snapshot}}).encode()}
    shutil.rmtree(folder, ignore_errors=True)
    folder.mkdir(parents=True)
    for name, content in files.items():
        (folder / name).write_bytes(content)
    return files


def in_flight(repo: Path, action: str) -> subprocess.CompletedProcess:
    return subprocess.run(["python3", "scripts/in_flight_checkpoints.py", action], cwd=repo, capture_output=True,
                          text=True)


def copied_md_steps(repo: Path) -> int:
    """The MD steps of the committed copy, read with tar itself (an independent reader)."""
    progress = subprocess.run(["tar", "-xOJf", COPY, "protocol.json"], cwd=repo, check=True, capture_output=True).stdout
    return json.loads(progress)["progress"]["md_steps"]


def commit_pass(repo: Path) -> None:
    subprocess.run(["bash", "scripts/commit_reference.sh", "once"], cwd=repo, check=True, capture_output=True)


def test_a_checkpoint_in_flight_is_committed_restored_and_dropped_with_its_packing(tmp_path):
    repo = make_repo(tmp_path)
    files = write_checkpoint(repo / CKPT, 393420)
    write_checkpoint(repo / "results/reference/checkpoints/frictional_A/N16000/seed3", 7)
    write(repo / "results/reference/packings/frictional_A/N16000/seed3.nc", "finished: its checkpoint is no copy")

    assert in_flight(repo, "save").returncode == 0
    assert git(repo, "ls-files", "results").split() == [COPY]  # not the finished packing's checkpoint
    assert "in flight" in git(repo, "log", "-1", "--format=%s")
    head = git(repo, "rev-parse", "HEAD")
    assert in_flight(repo, "save").stdout.startswith("no checkpoint")  # unchanged: nothing to commit again
    assert git(repo, "rev-parse", "HEAD") == head

    shutil.rmtree(repo / "results/reference/checkpoints")  # a fresh clone
    out = in_flight(repo, "restore")
    assert out.returncode == 0 and "restored 1 checkpoint(s)" in out.stdout
    assert {p.name: p.read_bytes() for p in (repo / CKPT).iterdir()} == files  # byte for byte
    # once per work tree: a checkpoint removed after its restore (the engine does so after a
    # timestep failure; by hand, to start again) is not brought back
    shutil.rmtree(repo / CKPT)
    assert "restored 0 checkpoint(s)" in in_flight(repo, "restore").stdout
    assert not (repo / CKPT).exists()

    # a later checkpoint of the work tree replaces the copy at the next save
    later = write_checkpoint(repo / CKPT, 500000, generation=7)
    assert "500000 MD steps" in in_flight(repo, "save").stdout
    assert copied_md_steps(repo) == 500000
    assert git(repo, "status", "--porcelain", "--", "results/reference/in_flight") == ""  # committed
    shutil.rmtree(repo / "results/reference/checkpoints")  # a fresh clone again
    write_checkpoint(repo / CKPT, 100)  # a run started again from nothing, before a restore
    assert "restored 1 checkpoint(s)" in in_flight(repo, "restore").stdout  # the copy is further on
    assert {p.name: p.read_bytes() for p in (repo / CKPT).iterdir()} == later  # no file of the other run left
    assert "restored 0 checkpoint(s)" in in_flight(repo, "restore").stdout  # the work tree's own is as far

    # a save never replaces a copy further on than the work tree's checkpoint of the same run
    write_checkpoint(repo / CKPT, 100)
    assert "kept, it is further on" in in_flight(repo, "save").stdout
    assert copied_md_steps(repo) == 500000

    # the packing finishes: the next pass commits it; the copy goes once the packing is committed
    write(repo / PACKING, "packing")
    commit_pass(repo)
    assert {PACKING, COPY} <= set(git(repo, "ls-tree", "-r", "--name-only", "HEAD", "results").split())
    commit_pass(repo)
    assert git(repo, "ls-files", "results").split() == ["results/reference/packings/frictional_A/N16000/seed3.nc",
                                                        PACKING]
    assert git(repo, "status", "--porcelain", "--", "results/reference/in_flight") == ""
    assert not (repo / COPY).exists()


def test_a_copy_of_other_parameters_is_replaced_and_never_restored_over_the_new_run(tmp_path):
    """A packing started again with other parameters (another fingerprint): its new checkpoint
    is not overwritten by the old copy, however far on that is, and replaces it at the next save."""
    repo = make_repo(tmp_path)
    write_checkpoint(repo / CKPT, 900000, fingerprint="old")
    assert in_flight(repo, "save").returncode == 0
    shutil.rmtree(repo / "results/reference/checkpoints")
    new = write_checkpoint(repo / CKPT, 1000, fingerprint="new")
    out = in_flight(repo, "restore")
    assert "other parameters" in out.stdout and "restored 0 checkpoint(s)" in out.stdout
    assert (repo / CKPT / "protocol.json").read_bytes() == new["protocol.json"]
    assert "1000 MD steps" in in_flight(repo, "save").stdout
    assert copied_md_steps(repo) == 1000


def test_no_copy_is_restored_onto_the_folder_of_a_running_packing(tmp_path):
    repo = make_repo(tmp_path)
    write_checkpoint(repo / CKPT, 900000)
    assert in_flight(repo, "save").returncode == 0
    shutil.rmtree(repo / "results/reference/checkpoints")
    # a stand-in for a packing of this work tree, on that checkpoint folder
    runner = subprocess.Popen(["python3", "-c", "import time; time.sleep(60)", "engine.simulate", "--checkpoint-dir",
                               CKPT], cwd=repo)
    try:
        out = in_flight(repo, "restore")
    finally:
        runner.kill()
        runner.wait()
    assert out.returncode == 0 and "a packing runs on it" in out.stdout
    assert not (repo / CKPT).exists()
    assert "restored 1 checkpoint(s)" in in_flight(repo, "restore").stdout  # once it has stopped


def test_the_committer_survives_a_busy_index_and_commits_no_removal(tmp_path):
    """A commit by hand at the same moment holds the index lock: the pass commits nothing and
    the next one commits the packing. A committed packing missing from the work tree (removed
    to be remade) is not committed as deleted."""
    repo = make_repo(tmp_path)
    write(repo / "results/reference/packings/frictional_A/N64/seed1.nc", "packing 1")
    commit_pass(repo)
    (repo / "results/reference/packings/frictional_A/N64/seed1.nc").unlink()  # being remade
    write(repo / "results/reference/packings/frictional_A/N64/seed2.nc", "packing 2")
    write(repo / "results/reference/benchmark_runs/rate/x3/seed1.json", "a record")  # the second git add runs too
    (repo / ".git/index.lock").write_text("")
    commit_pass(repo)  # exits 0, commits nothing
    assert git(repo, "ls-files", "results").split() == ["results/reference/packings/frictional_A/N64/seed1.nc"]
    (repo / ".git/index.lock").unlink()
    commit_pass(repo)
    assert git(repo, "ls-tree", "-r", "--name-only", "HEAD", "results").split() == [
        "results/reference/benchmark_runs/rate/x3/seed1.json",
        "results/reference/packings/frictional_A/N64/seed1.nc", "results/reference/packings/frictional_A/N64/seed2.nc"]


def load_script(repo: Path):
    spec = importlib.util.spec_from_file_location("in_flight_checkpoints", repo / "scripts/in_flight_checkpoints.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_checkpoint_of_earlier_code_being_written_is_not_copied(tmp_path):
    """Earlier engine code renamed fixed-name files into place, the progress last: a restart
    newer than the progress is a write under way, and no copy is taken of it."""
    repo = make_repo(tmp_path)
    folder = repo / CKPT
    folder.mkdir(parents=True)
    for name in ("state.restart", "before_stage.npz"):
        (folder / name).write_bytes(os.urandom(100))
    progress = folder / "protocol.json"
    progress.write_text(json.dumps({"fingerprint": "f", "progress": {"md_steps": 10}}))
    os.utime(progress, ns=(progress.stat().st_mtime_ns - 10**9,) * 2)  # restart renamed, progress not yet
    script = load_script(repo)
    with pytest.raises(RuntimeError, match="kept changing"):
        script.read_whole(folder, tries=2, wait_s=0.0)
    os.utime(progress)  # the progress renamed into place: the checkpoint is whole
    assert set(script.read_whole(folder, tries=1, wait_s=0.0)) == {"state.restart", "before_stage.npz",
                                                                   "protocol.json"}


def test_the_engine_resumes_a_restored_copy_of_its_checkpoint(tmp_path):
    """The copy holds what engine.checkpoint writes and reads, whatever its file names."""
    from engine.checkpoint import Checkpoint
    from engine.lammps_system import take_snapshot
    from engine_helpers import lammps_with, law, random_overlapping_state

    repo = make_repo(tmp_path)
    lmp = lammps_with(random_overlapping_state(5), law("A"), timestep=1e-5)
    lmp.command("run 10")
    snapshot = take_snapshot(lmp)
    checkpoint = Checkpoint(repo / CKPT, "f", rank=0)
    checkpoint.write(lmp, {"md_steps": 10}, (snapshot, {"md_steps": 0}))
    checkpoint.write(lmp, {"md_steps": 20}, (snapshot, {"md_steps": 10}))
    lmp.close()
    assert in_flight(repo, "save").returncode == 0
    shutil.rmtree(repo / "results/reference/checkpoints")
    assert "restored 1 checkpoint(s)" in in_flight(repo, "restore").stdout
    progress, (loaded, before) = Checkpoint(repo / CKPT, "f", rank=0).load()
    assert progress == {"md_steps": 20} and before == {"md_steps": 10}
    assert np.array_equal(loaded.positions, snapshot.positions)
