"""The largest N this machine holds: memory and speed of the engine on big systems.

For each N, in a fresh subprocess (so that its peak memory is its own): the seeded
random start at the study's initial packing fraction, the LAMMPS system with the
plugin, and ``steps`` MD steps of a compression stage (fix deform, as in the protocol).
Records the start's time, steps per second, atom-steps per second and the peak resident
memory; from the largest run, bytes per disk, and the N that the machine's memory would
hold at that rate (total memory from /proc/meminfo; dense packings have about twice
the neighbours of this dilute start, so take the estimate as an upper bound).

    python benchmarks/large_n.py --sizes 10000 100000 1000000 --steps 200 --out results/benchmarks/large_n.csv
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import time
from pathlib import Path

from formats.tables import write_csv

COLUMNS = ["n_particles", "start_seconds", "steps", "steps_per_second", "atom_steps_per_second", "peak_rss_mb",
           "bytes_per_disk", "machine_memory_gb", "largest_n_estimate"]


def one_size(n: int, steps: int) -> dict:
    from engine.initial_state import random_start
    from engine.lammps_system import create_system
    from engine.params import engine_parameters
    from engine.runtime import start_lammps

    p = engine_parameters({"initial_packing_fraction": 0.45, "timestep": 1e-4})
    t = time.perf_counter()
    state = random_start(n, p.radius_small, p.radius_large, p.initial_packing_fraction, seed=1)
    start_seconds = time.perf_counter() - t
    lmp = start_lammps()
    create_system(lmp, state, p.law(), p.checks(), p.timestep)
    lmp.command("fix drag all viscous 5.0")
    lmp.command("fix squeeze all deform 1 x erate -5e-6 y erate -5e-6 remap x")
    lmp.command("run 10")
    t = time.perf_counter()
    lmp.command(f"run {steps}")
    seconds = time.perf_counter() - t
    lmp.close()
    return {"n_particles": n, "start_seconds": start_seconds, "steps": steps, "steps_per_second": steps / seconds,
            "atom_steps_per_second": n * steps / seconds,
            "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0}


def machine_memory_gb() -> float:
    from engine.runtime import meminfo_bytes

    total = meminfo_bytes("MemTotal")
    return float("nan") if total is None else total / 1024**3


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", type=int, nargs="+", default=[10000, 100000, 1000000])
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--out", type=Path, default=Path("results/benchmarks/large_n.csv"))
    parser.add_argument("--one", type=int, help=argparse.SUPPRESS)  # child process: one size, JSON on stdout
    args = parser.parse_args()
    if args.one:
        print(json.dumps(one_size(args.one, args.steps)))
        return
    rows = []
    memory = machine_memory_gb()
    for n in args.sizes:
        done = subprocess.run([sys.executable, __file__, "--one", str(n), "--steps", str(args.steps)],
                              capture_output=True, text=True, check=True)
        row = json.loads(done.stdout.strip().splitlines()[-1])
        row["bytes_per_disk"] = row["peak_rss_mb"] * 1024**2 / n
        row["machine_memory_gb"] = memory
        print(f"N = {n}: start {row['start_seconds']:.1f} s, {row['atom_steps_per_second']:.3g} atom-steps/s, "
              f"peak {row['peak_rss_mb']:.0f} MB", flush=True)
        rows.append(row)
    largest = rows[-1]
    # the fixed cost (interpreter, libraries) is paid once: the slope between the two largest runs
    if len(rows) > 1:
        a, b = rows[-2], rows[-1]
        per_disk = (b["peak_rss_mb"] - a["peak_rss_mb"]) * 1024**2 / (b["n_particles"] - a["n_particles"])
    else:
        per_disk = largest["bytes_per_disk"]
    for row in rows:
        row["largest_n_estimate"] = int(memory * 1024**3 / per_disk)
    write_csv(rows, COLUMNS, args.out)
    print(f"marginal memory {per_disk:.0f} bytes per disk: {memory:.0f} GB holds about "
          f"{rows[-1]['largest_n_estimate']:.3g} disks (dilute start; dense packings need more)")


if __name__ == "__main__":
    main()
