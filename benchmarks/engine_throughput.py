"""Benchmark: contact-law plugin against LAMMPS's stock gran/hertz/history.

Both pair styles run the same dense packing (N disks quickly compressed to phi ~ 0.84
with the plugin, then frozen as the common start), with the same integrator, neighbour
settings and timestep, one after the other in this process.  Prints atom-steps per
second and the ratio plugin / stock.

    python benchmarks/engine_throughput.py [--n 6400] [--steps 4000]
    mpiexec -n 2 python benchmarks/engine_throughput.py      # the same on 2 ranks
    python benchmarks/engine_throughput.py --out table.csv   # also as a CSV table
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import numpy as np

from engine.cell import PeriodicCell
from engine.initial_state import random_start
from engine.lammps_system import create_system, read_state, world_rank, world_size
from engine.params import engine_parameters
from engine.runtime import finalize_mpi, start_lammps
from engine.state import DiskState
from formats.tables import write_csv


def dense_packing(n: int, seed: int):
    """A dense, contact-rich state: a random gas compressed to phi ~ 0.84 in 20k steps."""
    p = engine_parameters({"timestep": 1e-4})
    state = random_start(n, p.radius_small, p.radius_large, 0.45, seed)
    lmp = start_lammps()
    create_system(lmp, state, p.law(), p.checks(), p.timestep)
    factor = math.sqrt(0.45 / 0.84)
    lmp.command("fix drag all viscous 5.0")
    lmp.command(f"fix squeeze all deform 1 x scale {factor} y scale {factor} remap x")
    lmp.command("run 20000")
    lmp.command("unfix squeeze")
    lmp.command("run 5000")
    dense = read_state(lmp)
    rank, nprocs = world_rank(lmp), world_size(lmp)
    lmp.close()
    # store the grains in spatial order, as LAMMPS's own atom sorting would, so that
    # neither style is timed on a memory layout that it would sort away later
    order = np.lexsort((dense.positions[:, 0] // 1.0, dense.positions[:, 1] // 1.0))
    return DiskState(positions=dense.positions[order], radii=dense.radii[order], box=dense.box), rank, nprocs


def throughput(state, style: str, steps: int) -> float:
    """Atom-steps per second of one pair style on ``state``."""
    p = engine_parameters({"timestep": 1e-4, "model": "B" if style == "plugin model B" else "A"})
    lmp = start_lammps()
    create_system(lmp, state, p.law(), p.checks(), p.timestep)
    if style == "stock gran/hertz/history":
        lmp.command("uncompute contacts")
        # same constants: LAMMPS multiplies gamma by m_eff = 1/2, the paper's law halves gamma'
        lmp.command(f"pair_style gran/hertz/history {p.kn} {p.kt} {p.gamma_n} {p.gamma_t} {p.mu} 1")
        lmp.command("pair_coeff * *")
    lmp.command("fix drag all viscous 5.0")
    lmp.command("run 500")  # warm-up: neighbour lists, history allocation
    start = time.perf_counter()
    lmp.command(f"run {steps}")
    seconds = time.perf_counter() - start
    lmp.close()
    return state.n_particles * steps / seconds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--n", type=int, default=6400)
    parser.add_argument("--steps", type=int, default=4000)
    parser.add_argument("--repeats", type=int, default=3, help="alternate the styles this many times")
    parser.add_argument("--out", type=Path, help="also write the table here (CSV)")
    args = parser.parse_args()
    state, rank, nprocs = dense_packing(args.n, seed=1)
    styles = ["stock gran/hertz/history", "plugin model A", "plugin model B"]
    results: dict[str, list[float]] = {s: [] for s in styles}
    for _ in range(args.repeats):
        for style in styles:
            results[style].append(throughput(state, style, args.steps))
    if rank == 0:
        z = 2 * len(PeriodicCell(state.box).overlapping_pairs(state.positions, state.radii)) / args.n
        phi = np.pi * np.sum(state.radii**2) / (state.box[0] * state.box[1])
        print(f"dense packing: N = {args.n}, phi = {phi:.3f}, contacts per disk = {z:.2f}, {args.steps} steps per run, "
              f"best of {args.repeats}")
        stock = max(results[styles[0]])
        print(f"{'pair style':28s} {'atom-steps/s':>14s} {'ratio to stock':>15s}")
        for style in styles:
            best = max(results[style])
            print(f"{style:28s} {best:14.4g} {best / stock:15.3f}")
        if args.out:
            rows = [{"pair_style": style, "ranks": nprocs, "n_particles": args.n, "phi": phi, "z": z,
                     "steps": args.steps, "atom_steps_per_second": max(results[style]),
                     "ratio_to_stock": max(results[style]) / stock} for style in styles]
            write_csv(rows, list(rows[0]), args.out)


if __name__ == "__main__":
    main()
    finalize_mpi()  # the other ranks wait until rank 0 has written its table
