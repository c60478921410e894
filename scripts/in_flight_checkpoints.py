"""Carry the reference study's packings in flight from one session to the next, in git.

A packing at N = 16000 can take longer than a session, and its checkpoint
(results/reference/checkpoints/, ignored by git) is lost with the work tree. This keeps a
compressed copy of each such checkpoint under results/reference/in_flight/ (tracked):

    python3 scripts/in_flight_checkpoints.py save      # end of a session: copy and commit
    python3 scripts/in_flight_checkpoints.py restore   # start of a run (reference_study.sh)
    python3 scripts/in_flight_checkpoints.py prune     # drop the copies of finished packings
                                                       # (commit_reference.sh, every pass)

``save`` copies a checkpoint only when it is whole (the engine renames its progress file
into place last) and unchanged while it is read. ``restore`` unpacks a copy only where its
packing is not finished and the work tree holds no checkpoint of it, or one with fewer MD
steps; it refuses while a packing runs. Standard library only, so it runs before the
virtual environment exists."""

from __future__ import annotations

import argparse
import io
import json
import os
import shutil
import subprocess
import sys
import tarfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = Path("results/reference")
CHECKPOINTS = REFERENCE / "checkpoints"
COPIES = REFERENCE / "in_flight"
PACKINGS = REFERENCE / "packings"
PROGRESS = "protocol.json"  # written last by engine.checkpoint.Checkpoint.write
FILES = ("state.restart", "before_stage.npz", PROGRESS)


def packing_of(key: Path) -> Path:
    """The packing file of checkpoint KEY (CONDITION/N<n>/seed<s>)."""
    return PACKINGS / key.parent / f"{key.name}.nc"


def copy_of(key: Path) -> Path:
    return COPIES / key.parent / f"{key.name}.tar.xz"


def md_steps(progress_json: bytes) -> int:
    return int(json.loads(progress_json)["progress"]["md_steps"])


def read_whole(folder: Path, tries: int = 60, wait_s: float = 5.0) -> dict[str, bytes]:
    """The bytes of the checkpoint in FOLDER, read while no write was under way: the
    progress file is at least as new as the others, and nothing changed during the read."""
    for _ in range(tries):
        before = {name: (folder / name).stat() for name in FILES if (folder / name).exists()}
        stamps = {name: (st.st_mtime_ns, st.st_size) for name, st in before.items()}
        whole = PROGRESS in stamps and "state.restart" in stamps and all(
            stamp[0] <= stamps[PROGRESS][0] for stamp in stamps.values())
        if whole:
            data = {name: (folder / name).read_bytes() for name in stamps}
            after = {name: ((folder / name).stat().st_mtime_ns, (folder / name).stat().st_size)
                     for name in stamps}
            if after == stamps:
                return data
        time.sleep(wait_s)
    raise RuntimeError(f"{folder}: the checkpoint kept changing while it was read")


def in_flight() -> list[Path]:
    """The checkpoint folders (as CONDITION/N<n>/seed<s>) whose packing is not finished."""
    keys = sorted(p.relative_to(CHECKPOINTS) for p in CHECKPOINTS.glob("*/N*/seed*") if (p / PROGRESS).exists())
    return [key for key in keys if not packing_of(key).exists()]


def progress_in(copy: Path) -> bytes:
    with tarfile.open(copy, "r:xz") as tar:
        return tar.extractfile(PROGRESS).read()


def save() -> None:
    saved = []
    for key in in_flight():
        data = read_whole(CHECKPOINTS / key)
        target = copy_of(key)
        if target.exists():
            kept = progress_in(target)
            if kept == data[PROGRESS]:
                continue  # this checkpoint is the copy already kept
            if md_steps(kept) > md_steps(data[PROGRESS]):
                print(f"{target}: kept, it is further on ({md_steps(kept)} MD steps) than the work tree's "
                      f"checkpoint ({md_steps(data[PROGRESS])}); run restore before the packing")
                continue
        target.parent.mkdir(parents=True, exist_ok=True)
        tmp = target.with_name(f".{target.name}.tmp")
        with tarfile.open(tmp, "w:xz") as tar:
            for name, content in data.items():
                info = tarfile.TarInfo(name)
                info.size = len(content)
                tar.addfile(info, io.BytesIO(content))
        os.replace(tmp, target)
        saved.append(target)
        print(f"{target}: {md_steps(data[PROGRESS])} MD steps, {target.stat().st_size / 1e6:.1f} MB")
    if not saved:
        print("no checkpoint in flight to save")
        return
    subprocess.run(["git", "add", "--", *map(str, saved)], check=True)
    subprocess.run(["git", "commit", "-q", "-m", f"Reference study: checkpoint(s) of {len(saved)} packing(s) in flight",
                    "--", *map(str, saved)], check=True)


def packing_running() -> bool:
    """Whether a packing (engine.simulate) runs in this work tree."""
    found = subprocess.run(["pgrep", "-f", "engine.simulate"], capture_output=True, text=True).stdout.split()
    for pid in found:
        try:
            if Path(os.readlink(f"/proc/{pid}/cwd")) == ROOT:
                return True
        except OSError:  # ended meanwhile, or not ours to read
            continue
    return False


def restore() -> None:
    copies = sorted(COPIES.glob("*/N*/seed*.tar.xz"))
    if copies and packing_running():
        sys.exit("in_flight_checkpoints.py restore: a packing is running in this work tree (engine.simulate); "
                 "stop it first, or its checkpoint could be replaced under it")
    restored = 0
    for copy in copies:
        key = copy.relative_to(COPIES).parent / copy.name.removesuffix(".tar.xz")
        folder = CHECKPOINTS / key
        if packing_of(key).exists():
            continue
        local = folder / PROGRESS
        if local.exists() and md_steps(local.read_bytes()) >= md_steps(progress_in(copy)):
            continue  # the work tree's own checkpoint is as far on
        tmp = folder.with_name(f".{folder.name}.restoring")
        shutil.rmtree(tmp, ignore_errors=True)
        with tarfile.open(copy, "r:xz") as tar:
            tar.extractall(tmp, filter="data")
        shutil.rmtree(folder, ignore_errors=True)
        os.replace(tmp, folder)
        restored += 1
        print(f"{folder}: restored, {md_steps((folder / PROGRESS).read_bytes())} MD steps")
    print(f"restored {restored} checkpoint(s)")


def prune() -> None:
    for copy in sorted(COPIES.glob("*/N*/seed*.tar.xz")):
        key = copy.relative_to(COPIES).parent / copy.name.removesuffix(".tar.xz")
        if packing_of(key).exists():
            tracked = subprocess.run(["git", "ls-files", "--error-unmatch", "--", str(copy)],
                                     capture_output=True).returncode == 0
            if tracked:
                subprocess.run(["git", "rm", "-q", "--", str(copy)], check=True)
            else:
                copy.unlink()
            print(f"{copy}: its packing is finished; removed")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("action", choices=("save", "restore", "prune"))
    action = parser.parse_args(argv).action
    os.chdir(ROOT)
    {"save": save, "restore": restore, "prune": prune}[action]()


if __name__ == "__main__":
    main()
