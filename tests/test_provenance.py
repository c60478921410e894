"""The provenance's workflow commit: changes to the workflow are named, the study's own
outputs under results/ are not changes."""

from __future__ import annotations

import subprocess
from pathlib import Path

from analysis.summary import workflow_commit


def git(repo: Path, *args: str) -> str:
    return subprocess.run(["git", *args], cwd=repo, check=True, capture_output=True, text=True).stdout.strip()


def make_checkout(tmp_path: Path) -> Path:
    repo = tmp_path / "repo"
    (repo / "src").mkdir(parents=True)
    (repo / "src" / "module.py").write_text("x = 1\n")
    git(repo, "init", "-q")
    git(repo, "add", ".")
    git(repo, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", "first")
    return repo


def test_outputs_under_results_do_not_make_the_workflow_dirty(tmp_path):
    repo = make_checkout(tmp_path)
    (repo / "results" / "reference").mkdir(parents=True)
    (repo / "results" / "reference" / "claims.md").write_text("verdicts\n")
    line = workflow_commit(repo / "src")  # from a subfolder, as the module calls it
    assert line == f"workflow commit {git(repo, 'rev-parse', 'HEAD')}"


def test_a_changed_and_a_new_code_file_are_named(tmp_path):
    repo = make_checkout(tmp_path)
    (repo / "src" / "module.py").write_text("x = 2\n")
    (repo / "new.py").write_text("y = 1\n")
    line = workflow_commit(repo / "src")
    assert "with uncommitted changes to" in line
    assert "src/module.py" in line and "new.py" in line


def test_many_changes_are_counted_not_all_listed(tmp_path):
    repo = make_checkout(tmp_path)
    for i in range(7):
        (repo / f"extra{i}.py").write_text("")
    assert workflow_commit(repo, listed=5).endswith(", and 2 more")


def test_outside_a_checkout_it_says_so(tmp_path):
    assert workflow_commit(tmp_path) == "workflow commit: unknown (not a git checkout)"
