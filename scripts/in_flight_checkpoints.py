"""Carry the reference study's packings in flight from one session to the next, in git.

A packing at N = 16000 can take longer than a session, and its checkpoint
(results/reference/checkpoints/, ignored by git) is lost with the work tree. This keeps a
compressed copy of each such checkpoint under results/reference/in_flight/ (tracked):

    python3 scripts/in_flight_checkpoints.py save      # end of a session: copy and commit
    python3 scripts/in_flight_checkpoints.py restore   # start of a run (reference_study.sh)
    python3 scripts/in_flight_checkpoints.py prune     # drop the copies of committed packings
                                                       # (commit_reference.sh, every pass)

``save`` copies a checkpoint only when it is whole and unchanged while it is read. A copy
is replaced by a checkpoint further on, or by one of other parameters (the fingerprint:
the packing was started again). ``restore`` unpacks a copy once per work tree, where its
packing is not finished, no packing runs on its checkpoint folder, and the work tree holds
no checkpoint of it or one of the same parameters with fewer MD steps; a checkpoint that
was removed after its restore (by the engine, or by hand to start again) is not brought
back. Standard library only, so it runs before the virtual environment exists."""

from __future__ import annotations

import argparse
import hashlib
import io
import json
import os
import shutil
import subprocess
import tarfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = Path("results/reference")
CHECKPOINTS = REFERENCE / "checkpoints"
COPIES = REFERENCE / "in_flight"
PACKINGS = REFERENCE / "packings"
RESTORED = CHECKPOINTS / ".restored"  # which copy each checkpoint folder was restored from
PROGRESS = "protocol.json"  # engine.checkpoint.Checkpoint.progress_file: renamed into place last
LEGACY_FILES = ("state.restart", "before_stage.npz")  # earlier engine code's fixed names


def packing_of(key: Path) -> Path:
    """The packing file of checkpoint KEY (CONDITION/N<n>/seed<s>)."""
    return PACKINGS / key.parent / f"{key.name}.nc"


def copy_of(key: Path) -> Path:
    return COPIES / key.parent / f"{key.name}.tar.xz"


def key_of(copy: Path) -> Path:
    return copy.relative_to(COPIES).parent / copy.name.removesuffix(".tar.xz")


def progress_of(progress_json: bytes) -> tuple[str, int]:
    """The fingerprint and MD steps of a checkpoint's progress file."""
    saved = json.loads(progress_json)
    return saved.get("fingerprint", ""), int(saved["progress"]["md_steps"])


def named_files(progress_json: bytes) -> list[str] | None:
    """The files a progress file names (engine code that writes generations), or None for
    earlier code's fixed names."""
    named = json.loads(progress_json).get("files")
    return None if named is None else [name for name in named.values() if name]


def read_once(folder: Path) -> dict[str, bytes] | None:
    """The checkpoint in FOLDER, if it was whole and unchanged while read, else None."""
    progress = (folder / PROGRESS).read_bytes()
    names = named_files(progress)
    if names is not None:  # the files of a generation never change; a newer one replaces them whole
        data = {name: (folder / name).read_bytes() for name in names}
        return {**data, PROGRESS: progress} if (folder / PROGRESS).read_bytes() == progress else None
    # earlier code renamed its fixed-name files into place one by one, the progress last: the
    # checkpoint is whole when the progress is the newest, and nothing changed while read
    names = [name for name in LEGACY_FILES if (folder / name).exists()]

    def stamps() -> dict[str, tuple[int, int, int]]:
        return {name: ((st := (folder / name).stat()).st_mtime_ns, st.st_size, st.st_ino) for name in [*names, PROGRESS]}

    before = stamps()
    if "state.restart" not in names or any(stamp[0] > before[PROGRESS][0] for stamp in before.values()):
        return None
    data = {name: (folder / name).read_bytes() for name in [*names, PROGRESS]}
    return data if stamps() == before else None


def read_whole(folder: Path, tries: int = 60, wait_s: float = 5.0) -> dict[str, bytes] | None:
    """The bytes of the checkpoint in FOLDER, read while no write was under way; None if the
    folder went away meanwhile (its packing finished)."""
    for _ in range(tries):
        if not (folder / PROGRESS).exists():
            return None
        try:
            data = read_once(folder)
        except FileNotFoundError:  # a newer generation replaced the files while they were read
            data = None
        if data is not None:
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


def write_copy(target: Path, data: dict[str, bytes]) -> None:
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = target.with_name(f".{target.name}.tmp")
    with tarfile.open(tmp, "w:xz") as tar:
        for name, content in data.items():
            info = tarfile.TarInfo(name)
            info.size = len(content)
            tar.addfile(info, io.BytesIO(content))
    os.replace(tmp, target)


def save_one(key: Path) -> Path | None:
    """Copy the checkpoint of KEY if the copy kept is not it, nor further on; the copy written."""
    data = read_whole(CHECKPOINTS / key)
    if data is None:
        return None
    target = copy_of(key)
    fingerprint, steps = progress_of(data[PROGRESS])
    if target.exists():
        kept = progress_in(target)
        if kept == data[PROGRESS]:
            return None  # this checkpoint is the copy already kept
        kept_fingerprint, kept_steps = progress_of(kept)
        if kept_fingerprint == fingerprint and kept_steps > steps:
            print(f"{target}: kept, it is further on ({kept_steps} MD steps) than the work tree's checkpoint "
                  f"({steps}); run restore before the packing")
            return None
    write_copy(target, data)
    print(f"{target}: {steps} MD steps, {target.stat().st_size / 1e6:.1f} MB")
    return target


def save() -> None:
    saved, failed = [], []
    for key in in_flight():
        try:
            target = save_one(key)
        except (OSError, RuntimeError, ValueError, KeyError) as error:  # one packing's trouble spares the others
            print(f"{key}: not saved: {error}")
            failed.append(key)
            continue
        if target is not None:
            saved.append(target)
    if saved:
        subprocess.run(["git", "add", "--", *map(str, saved)], check=True)
        subprocess.run(["git", "commit", "-q", "-m", f"Reference study: checkpoint(s) of {len(saved)} packing(s) in flight",
                        "--", *map(str, saved)], check=True)
    else:
        print("no checkpoint in flight to save")
    if failed:
        raise SystemExit(f"in_flight_checkpoints.py save: {len(failed)} checkpoint(s) not saved")


def folders_in_use() -> set[Path]:
    """The checkpoint folders of the packings (engine.simulate) running in this work tree."""
    found = subprocess.run(["pgrep", "-f", "engine.simulate"], capture_output=True, text=True).stdout.split()
    in_use = set()
    for pid in found:
        try:
            if Path(os.readlink(f"/proc/{pid}/cwd")) != ROOT:
                continue
            argv = Path(f"/proc/{pid}/cmdline").read_bytes().decode().split("\0")
        except OSError:  # ended meanwhile, or not ours to read
            continue
        if "--checkpoint-dir" in argv[:-1]:
            folder = Path(os.path.normpath(argv[argv.index("--checkpoint-dir") + 1]))
            in_use.add(folder.relative_to(ROOT) if folder.is_absolute() and folder.is_relative_to(ROOT) else folder)
    return in_use


def content_id(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def restore_one(copy: Path, in_use: set[Path]) -> bool:
    key = key_of(copy)
    folder = CHECKPOINTS / key
    if packing_of(key).exists():
        return False
    if folder in in_use:
        print(f"{folder}: a packing runs on it; its copy is not restored")
        return False
    marker = RESTORED / key.parent / f"{key.name}.sha256"
    copy_id = content_id(copy)
    if marker.exists() and marker.read_text().strip() == copy_id:
        return False  # restored once already: a checkpoint removed since stays removed
    copied = progress_of(progress_in(copy))
    local = folder / PROGRESS
    if local.exists():
        fingerprint, steps = progress_of(local.read_bytes())
        if fingerprint != copied[0]:
            print(f"{folder}: holds a checkpoint of other parameters; its copy is not restored")
            return False
        if steps >= copied[1]:
            return False  # the work tree's own checkpoint is as far on
    tmp = folder.with_name(f".{folder.name}.restoring")
    shutil.rmtree(tmp, ignore_errors=True)
    with tarfile.open(copy, "r:xz") as tar:
        tar.extractall(tmp, filter="data")
    shutil.rmtree(folder, ignore_errors=True)
    folder.parent.mkdir(parents=True, exist_ok=True)
    os.replace(tmp, folder)
    marker.parent.mkdir(parents=True, exist_ok=True)
    marker.write_text(copy_id + "\n")
    print(f"{folder}: restored, {copied[1]} MD steps")
    return True


def restore() -> None:
    copies = sorted(COPIES.glob("*/N*/seed*.tar.xz"))
    in_use = folders_in_use() if copies else set()
    restored = sum(restore_one(copy, in_use) for copy in copies)
    print(f"restored {restored} checkpoint(s)")


def committed(path: Path) -> bool:
    return subprocess.run(["git", "cat-file", "-e", f"HEAD:{path.as_posix()}"], capture_output=True).returncode == 0


def prune() -> None:
    """Remove (and stage the removal of) the copies whose packing is committed; a packing made
    but not yet committed keeps its copy, so that no commit holds neither."""
    for copy in sorted(COPIES.glob("*/N*/seed*.tar.xz")):
        packing = packing_of(key_of(copy))
        if packing.exists() and committed(packing):
            subprocess.run(["git", "rm", "-q", "-f", "--ignore-unmatch", "--", str(copy)], check=True)
            copy.unlink(missing_ok=True)
            print(f"{copy}: its packing is committed; removed")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("action", choices=("save", "restore", "prune"))
    action = parser.parse_args(argv).action
    os.chdir(ROOT)
    {"save": save, "restore": restore, "prune": prune}[action]()


if __name__ == "__main__":
    main()
