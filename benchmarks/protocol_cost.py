"""Benchmark: the adaptive relaxation against the fixed schedule, same final state?

For several seeds, makes the packing twice, with ``relaxation: fixed`` (every
relaxation stage runs ``relaxation_steps``, the paper's schedule) and with
``relaxation: adaptive`` (a stage ends once the grains are at rest or the force
residual is under tolerance), and prints MD steps, wall time, and the final packing
fraction, pressure and coordination number z = 2 N_c / N, with means and standard
deviations over seeds.

    python benchmarks/protocol_cost.py [--n 128] [--seeds 3] [--config tests/fast_engine.yaml]
        [--set relaxation_steps=50000 ...]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from engine.packing_io import read_packing
from engine.simulate import make_packing, parameters_from_args

ROOT = Path(__file__).resolve().parents[1]


def one_packing(config: Path, settings: list[str], n: int, seed: int) -> dict[str, float]:
    params = parameters_from_args(config, settings)
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "packing.nc"
        start = time.perf_counter()
        make_packing(params, n, seed, out, verbose=False)
        seconds = time.perf_counter() - start
        ds = read_packing(out)
    return {"steps": ds.attrs["md_steps"], "seconds": seconds, "phi": ds.attrs["packing_fraction"],
            "P": ds.attrs["pressure"], "z": 2 * ds.sizes["contact"] / n}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--n", type=int, default=128)
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--config", type=Path, default=ROOT / "tests" / "fast_engine.yaml")
    parser.add_argument("--set", action="append", default=["relaxation_steps=50000"], metavar="KEY=VALUE")
    args = parser.parse_args()
    rows = {}
    for mode in ("fixed", "adaptive"):
        rows[mode] = [one_packing(args.config, [*args.set, f"relaxation={mode}"], args.n, seed)
                      for seed in range(1, args.seeds + 1)]
    print(f"N = {args.n}, seeds 1..{args.seeds}, config {args.config.name}, settings {' '.join(args.set)}")
    print(f"{'relaxation':10s} {'MD steps':>12s} {'wall s':>8s} {'phi':>16s} {'P':>16s} {'z':>14s}")
    for mode, results in rows.items():
        col = {k: np.array([r[k] for r in results]) for k in results[0]}
        print(f"{mode:10s} {col['steps'].mean():12.4g} {col['seconds'].mean():8.2f} "
              f"{col['phi'].mean():9.4f}±{col['phi'].std(ddof=1):.4f} {col['P'].mean():9.3f}±{col['P'].std(ddof=1):.3f} "
              f"{col['z'].mean():8.3f}±{col['z'].std(ddof=1):.3f}")
    fixed, adaptive = (np.mean([r["steps"] for r in rows[m]]) for m in ("fixed", "adaptive"))
    wall_f, wall_a = (np.mean([r["seconds"] for r in rows[m]]) for m in ("fixed", "adaptive"))
    print(f"adaptive / fixed: {adaptive / fixed:.3f} of the MD steps, {wall_a / wall_f:.3f} of the wall time")


if __name__ == "__main__":
    main()
