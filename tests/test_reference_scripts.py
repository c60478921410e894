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


def write_checkpoint(folder: Path, md_steps: int) -> dict[str, bytes]:
    """A checkpoint as engine.checkpoint writes it: restart and snapshot, then the progress."""
    files = {"state.restart": os.urandom(4096), "before_stage.npz": os.urandom(2048),
             "protocol.json": json.dumps({"fingerprint": "f", "progress": {"md_steps": md_steps}}).encode()}
    folder.mkdir(parents=True, exist_ok=True)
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

    # a later checkpoint of the work tree replaces the copy at the next save
    later = write_checkpoint(repo / CKPT, 500000)
    assert "500000 MD steps" in in_flight(repo, "save").stdout
    assert copied_md_steps(repo) == 500000
    assert git(repo, "status", "--porcelain", "--", "results/reference/in_flight") == ""  # committed
    write_checkpoint(repo / CKPT, 100)  # a run started again from nothing, before a restore
    assert "restored 1 checkpoint(s)" in in_flight(repo, "restore").stdout  # the copy is further on
    assert (repo / CKPT / "protocol.json").read_bytes() == later["protocol.json"]
    assert "restored 0 checkpoint(s)" in in_flight(repo, "restore").stdout  # the work tree's own is as far

    # a save never replaces a copy further on than the work tree's checkpoint
    write_checkpoint(repo / CKPT, 100)
    out = in_flight(repo, "save")
    assert "kept, it is further on" in out.stdout
    assert copied_md_steps(repo) == 500000

    # the packing finishes: the next commit pass commits it and drops the copy
    write(repo / PACKING, "packing")
    subprocess.run(["bash", "scripts/commit_reference.sh", "once"], cwd=repo, check=True, capture_output=True)
    assert git(repo, "ls-files", "results").split() == ["results/reference/packings/frictional_A/N16000/seed3.nc",
                                                        PACKING]
    assert git(repo, "status", "--porcelain", "--", "results/reference/in_flight") == ""
    assert not (repo / COPY).exists()


def load_script(repo: Path):
    spec = importlib.util.spec_from_file_location("in_flight_checkpoints", repo / "scripts/in_flight_checkpoints.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_checkpoint_being_written_is_not_copied(tmp_path):
    """The engine renames the restart file into place before the progress file: a restart
    newer than the progress is a write under way, and no copy is taken of it."""
    repo = make_repo(tmp_path)
    folder = repo / CKPT
    write_checkpoint(folder, 10)
    progress = folder / "protocol.json"
    os.utime(progress, ns=(progress.stat().st_mtime_ns - 10**9,) * 2)  # restart renamed, progress not yet
    script = load_script(repo)
    with pytest.raises(RuntimeError, match="kept changing"):
        script.read_whole(folder, tries=2, wait_s=0.0)
    os.utime(progress)  # the progress renamed into place: the checkpoint is whole
    assert set(script.read_whole(folder, tries=1, wait_s=0.0)) == {"state.restart", "before_stage.npz",
                                                                   "protocol.json"}
