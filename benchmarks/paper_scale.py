"""results/benchmarks/paper_scale.csv: the cost and state of one packing at the paper's
scale (rule bench_paper_scale_packing), against the goal of a paper-faithful
N = 16000 packing in <= 1 hour on this 2-core machine.

Wall time is the engine's own, summed over resumes from checkpoints (attribute
``wall_seconds``); MD steps, cycles and rollbacks come from the protocol trace.
Run by rules/benchmarks.smk (``snakemake`` object).
"""

from pathlib import Path

import numpy as np

from formats.packing import read_packing
from formats.tables import write_csv

COLUMNS = ["n_particles", "ranks", "wall_s", "goal_s", "wall_over_goal", "md_steps", "atom_steps_per_s", "cycles",
           "rollbacks", "dilute_md_steps", "jamming_md_steps", "final_md_steps", "phi_J", "phi", "z", "pressure",
           "max_force_residual", "max_torque_residual", "min_timestep", "max_timestep"]


def paper_scale_row(path: Path, ranks: int, goal: float) -> dict:
    ds = read_packing(path)
    a, kind = dict(ds.attrs), ds["trace_kind"].values.astype(str)
    steps, pressure = ds["trace_md_steps"].values, ds["trace_pressure"].values
    dt = ds["trace_timestep"].values
    n, contacts = int(a["n_particles"]), ds.sizes["contact"]
    first_jammed = int(np.argmax(pressure > float(a["engine_jamming_pressure"])))
    final = kind == "final"
    return {
        "n_particles": n, "ranks": ranks, "wall_s": a["wall_seconds"], "goal_s": goal,
        "wall_over_goal": a["wall_seconds"] / goal, "md_steps": a["md_steps"],
        "atom_steps_per_s": n * a["md_steps"] / a["wall_seconds"], "cycles": a["compression_cycles"],
        "rollbacks": int(np.sum(kind == "rollback")),
        "dilute_md_steps": int(steps[:first_jammed].sum()),
        "jamming_md_steps": int(steps[first_jammed:][~final[first_jammed:]].sum()),
        "final_md_steps": int(steps[final].sum()),
        "phi_J": a["jamming_packing_fraction"], "phi": a["packing_fraction"], "z": 2.0 * contacts / n,
        "pressure": a["pressure"], "max_force_residual": a["max_force_residual"],
        "max_torque_residual": a["max_torque_residual"],
        "min_timestep": float(dt[steps > 0].min()), "max_timestep": float(dt[steps > 0].max()),
    }


def main(snakemake) -> None:
    row = paper_scale_row(Path(snakemake.input.packing[0]), int(snakemake.params.ranks), float(snakemake.params.goal))
    write_csv([row], COLUMNS, Path(snakemake.output[0]))


if "snakemake" in globals():
    main(snakemake)  # noqa: F821
