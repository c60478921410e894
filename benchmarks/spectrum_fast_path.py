"""Benchmark: Hardy spectrum fast path (Gauss-Legendre + FINUFFT) against the direct sum,
and the whole per-sample analysis, on a dense 16000-disk packing.

The packing is a dense disordered state made by compressing a random gas with the
plugin (phi ~ 0.84, ~2 contacts per disk; its forces come from the contact law, which
is all the timing and the error need).  For each tolerance: wall time (one core) and
the error max|fast - direct| / max|direct| over the 4 components and the full
(2 n_max + 1)^2 grid.  Writes a table (CSV) and a plot.

    python benchmarks/spectrum_fast_path.py [--n 16000] [--n-max 128] [--out results/benchmarks]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from analysis.balance import balance_residuals
from analysis.fields import coarse_grained_fields
from analysis.network import ContactNetwork
from analysis.spectrum import hardy_spectrum_direct, hardy_spectrum_nufft
from analysis.variance import pressure_variance
from engine.cell import PeriodicCell
from engine.contact_law import evaluate_contacts
from engine.params import engine_parameters
from formats.tables import save_figure, write_csv

TOLERANCES = (1e-3, 1e-6, 1e-9, 1e-10, 1e-11, 1e-12, 1e-14)


def dense_network(n: int) -> ContactNetwork:
    import sys

    sys.path.insert(0, str(Path(__file__).parent))
    from engine_throughput import dense_packing

    state = dense_packing(n, seed=2)[0]
    p = engine_parameters()
    pairs = PeriodicCell(state.box).overlapping_pairs(state.positions, state.radii)
    contacts = evaluate_contacts(pairs, state.positions, state.velocities, state.omegas, state.radii, state.box,
                                 np.zeros(len(pairs)), p.law())
    return ContactNetwork(state.positions, contacts.i, contacts.j, contacts.branch, contacts.force, state.box[0])


def timed(function, repeats: int = 3):
    best, result = float("inf"), None
    for _ in range(repeats):
        start = time.perf_counter()
        result = function()
        best = min(best, time.perf_counter() - start)
    return best, result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--n", type=int, default=16000)
    parser.add_argument("--n-max", type=int, default=128)
    parser.add_argument("--out", type=Path, default=Path("results/benchmarks"))
    args = parser.parse_args()
    network = dense_network(args.n)
    print(f"packing: N = {args.n}, contacts = {network.n_contacts}, L = {network.box_length:.2f}, "
          f"grid {2 * args.n_max + 1}^2, one core")
    direct_seconds, direct = timed(lambda: hardy_spectrum_direct(network, args.n_max), repeats=1)
    scale = np.max(np.abs(direct.values))
    rows = [{"method": "direct", "tolerance": "", "seconds": direct_seconds, "error": 0.0}]
    for tolerance in TOLERANCES:
        seconds, fast = timed(lambda tol=tolerance: hardy_spectrum_nufft(network, args.n_max, tol))
        error = float(np.max(np.abs(fast.values - direct.values)) / scale)
        rows.append({"method": "nufft", "tolerance": tolerance, "seconds": seconds, "error": error})
    print(f"{'method':8s} {'tolerance':>10s} {'seconds':>9s} {'rel. error':>11s} {'speed-up':>9s}")
    for row in rows:
        tol = f"{row['tolerance']:.0e}" if row["tolerance"] != "" else "-"
        print(f"{row['method']:8s} {tol:>10s} {row['seconds']:9.3f} {row['error']:11.2e} "
              f"{direct_seconds / row['seconds']:9.1f}")

    # the whole per-sample analysis at the default tolerance
    def per_sample():
        spectrum = hardy_spectrum_nufft(network, args.n_max, 1e-12)
        balance_residuals(spectrum)
        coarse_grained_fields(spectrum, cutoff=2.0)
        pressure_variance(spectrum.values[0][None], spectrum.k, network.box_length,
                          np.geomspace(1.0, network.box_length / 4, 16))
        return spectrum

    seconds, _ = timed(per_sample)
    print(f"per-sample analysis (spectrum 1e-12, balance checks, 4 fields, V_P at 16 radii): {seconds:.3f} s")

    for row in rows:
        row["speed_up"] = direct_seconds / row["seconds"]
    rows.append({"method": "per-sample analysis", "tolerance": 1e-12, "seconds": seconds})
    write_csv(rows, ["method", "tolerance", "seconds", "error", "speed_up"], args.out / "spectrum_fast_path.csv")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fast_rows = [r for r in rows if r["method"] == "nufft"]
    fig, ax = plt.subplots(figsize=(4.5, 3.4), constrained_layout=True)
    ax.loglog([r["seconds"] for r in fast_rows], [max(r["error"], 1e-17) for r in fast_rows], "o-", label="NUFFT fast path")
    for r in fast_rows:
        ax.annotate(f"tol {r['tolerance']:.0e}", (r["seconds"], max(r["error"], 1e-17)), fontsize=7,
                    xytext=(4, 2), textcoords="offset points")
    ax.axvline(direct_seconds, color="k", ls="--", label=f"direct sum ({direct_seconds:.0f} s)")
    ax.set_xlabel("wall time on one core [s]")
    ax.set_ylabel("max relative error vs direct sum")
    ax.set_title(f"Hardy spectrum, N = {args.n}, {network.n_contacts} contacts, {2 * args.n_max + 1}$^2$ k", fontsize=8)
    ax.legend(fontsize=7)
    save_figure(fig, args.out / "spectrum_fast_path")
    print(f"wrote {args.out / 'spectrum_fast_path.csv'} and .png/.pdf")


if __name__ == "__main__":
    main()
