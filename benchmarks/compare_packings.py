"""Two sets of packings of the same seeds, compared seed by seed: the paired test of a
protocol change (e.g. the final relaxation's damping) on what the study reports.

For every ``{condition}/N{n}/seed{s}.nc`` present under both folders:

* ``same_before_final``: whether the two protocol traces agree bit for bit up to the
  first final relaxation (packing fraction, pressure, MD steps, timestep of every stage);
* ``first_final_failed_*``: whether that set's first final relaxation failed (the
  protocol then compressed on);
* final states: packing fraction phi, pressure P [force/length], coordination z = 2 N_c / N,
  sliding fraction, and the packing's own low-k power A |sigma_1(k)|^2 over the wavevectors
  of shells 1..``--shells`` (the Hardy spectrum, Eq. hardy; the per-seed quantity whose
  ensemble mean is C_ring_11 there), each with its relative difference (second / first - 1).

A summary per condition and size gives the mean and standard error of the paired
differences, over all seeds and over the seeds whose first set's first final relaxation
succeeded (where the two protocols part only inside the final relaxation).

    python benchmarks/compare_packings.py OLD_FOLDER NEW_FOLDER --out comparison.csv
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from analysis.correlations import low_k_power
from analysis.network import network_from_dataset
from analysis.packing_stats import packing_statistics
from analysis.spectrum import hardy_spectrum_nufft
from formats.packing import read_packing
from formats.tables import write_csv

TRACE = ("trace_packing_fraction", "trace_pressure", "trace_md_steps", "trace_timestep")
COLUMNS = ["condition", "n", "seed", "same_before_final", "first_final_failed_first", "first_final_failed_second",
           "phi_first", "phi_second", "pressure_first", "pressure_second", "z_first", "z_second",
           "sliding_first", "sliding_second", "low_k_power_first", "low_k_power_second", "rel_d_low_k_power",
           "rel_d_pressure", "d_z", "d_phi"]


def first_final(ds) -> int:
    """Index of the first final-relaxation row of the trace."""
    return int(np.argmax(ds["trace_kind"].values.astype(str) == "final"))


def first_final_failed(ds) -> bool:
    """The protocol compressed again after its first final relaxation."""
    kinds = ds["trace_kind"].values.astype(str)
    return bool(np.any(kinds[first_final(ds):] == "compress"))


def same_before_final(a, b) -> bool:
    i, j = first_final(a), first_final(b)
    return i == j and all(np.array_equal(a[name].values[:i], b[name].values[:j]) for name in TRACE)


def state(ds, shells: int) -> dict:
    spectrum = hardy_spectrum_nufft(network_from_dataset(ds), shells + 1, 1e-12)
    stats = packing_statistics(ds)
    return {"phi": float(ds.attrs["packing_fraction"]), "pressure": float(ds.attrs["pressure"]),
            "z": stats["z"], "sliding": stats["sliding_fraction"],
            "low_k_power": low_k_power(spectrum.values, spectrum.k, spectrum.box_length, shells)}


def compare(first: Path, second: Path, shells: int) -> list[dict]:
    rows = []
    for path in sorted(first.glob("*/N*/seed*.nc")):
        other = second / path.relative_to(first)
        if not other.exists():
            continue
        a, b = read_packing(path), read_packing(other)
        sa, sb = state(a, shells), state(b, shells)
        row = {"condition": path.parts[-3], "n": int(path.parts[-2][1:]), "seed": int(path.stem[4:]),
               "same_before_final": same_before_final(a, b),
               "first_final_failed_first": first_final_failed(a), "first_final_failed_second": first_final_failed(b)}
        row.update({f"{key}_first": value for key, value in sa.items()})
        row.update({f"{key}_second": value for key, value in sb.items()})
        row.update(rel_d_low_k_power=sb["low_k_power"] / sa["low_k_power"] - 1,
                   rel_d_pressure=sb["pressure"] / sa["pressure"] - 1, d_z=sb["z"] - sa["z"], d_phi=sb["phi"] - sa["phi"])
        rows.append(row)
    return rows


def mean_se(values: list[float]) -> str:
    a = np.asarray(values, dtype=float)
    if a.size < 2:
        return f"{a.mean():.3g} (1 seed)" if a.size else "-"
    return f"{a.mean():.3g} ± {a.std(ddof=1) / np.sqrt(a.size):.2g}"


def summary(rows: list[dict]) -> list[str]:
    lines = ["| condition | N | seeds | same before final | failed first final (first / second) | "
             "rel. d low-k power, all | same, first final succeeded | rel. d P | d z |", "|" + "---|" * 9]
    for key in sorted({(r["condition"], r["n"]) for r in rows}):
        group = [r for r in rows if (r["condition"], r["n"]) == key]
        kept = [r for r in group if not r["first_final_failed_first"]]
        lines.append(f"| {key[0]} | {key[1]} | {len(group)} | {sum(r['same_before_final'] for r in group)} | "
                     f"{sum(r['first_final_failed_first'] for r in group)} / "
                     f"{sum(r['first_final_failed_second'] for r in group)} | "
                     f"{mean_se([r['rel_d_low_k_power'] for r in group])} | "
                     f"{mean_se([r['rel_d_low_k_power'] for r in kept])} | "
                     f"{mean_se([r['rel_d_pressure'] for r in group])} | {mean_se([r['d_z'] for r in group])} |")
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("first", type=Path, help="folder of {condition}/N{n}/seed{s}.nc (the reference set)")
    parser.add_argument("second", type=Path, help="folder of the same layout (the changed protocol)")
    parser.add_argument("--shells", type=int, default=2, help="lowest shells of the low-k power")
    parser.add_argument("--out", type=Path, required=True, help="CSV, one row per seed")
    args = parser.parse_args()
    for folder in (args.first, args.second):
        if not folder.is_dir():
            parser.error(f"{folder}: no such folder")
    rows = compare(args.first, args.second, args.shells)
    if not rows:
        parser.error("no packing of the same condition, size and seed in both folders")
    write_csv(rows, COLUMNS, args.out)
    print("\n".join(summary(rows)))


if __name__ == "__main__":
    main()
