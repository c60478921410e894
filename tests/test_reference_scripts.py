"""The reference run's helper scripts (scripts/commit_reference.sh, scripts/restore_benchmark_runs.sh):
finished packings and long-sweep records are committed under results/reference/, and the
records come back to results/benchmarks/runs/ from a fresh clone."""

import shutil
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SCRIPTS = ("commit_reference.sh", "restore_benchmark_runs.sh")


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
