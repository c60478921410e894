"""Table and plot of one benchmark sweep: cost against the error of what the study reports.

Input: the JSON records of :mod:`run_point` (one per point and seed) and their spectra.
For each point (the first is the reference):

* cost: mean wall seconds per packing (over every process of a resumed run; a packing
  reused from a study: its file's count), CPU seconds (runs neither resumed nor reused),
  peak memory, MD steps;
* final state: packing fraction phi, pressure P, coordination z (mean and standard error
  over seeds), largest force/torque residual, largest balance residuals of Eqs. (div)
  and (mech) over the spectra;
* from the point's ensemble (:func:`analysis.ensemble.ensemble_dataset`): the low-k
  C_ring_11 (mean over the lowest shells; standard error from the scatter of the
  packings' shares of it, so the shells' covariance counts); the off-diagonal
  C_ring_13 over C_ring_11 there (zero by symmetry in the ensemble mean: what is left is
  sample noise, the "numerical inaccuracies" of the paper's Fig. 4); the spread of the four
  off-diagonal entries C_ring_13, 14, 23, 24 (equal wherever balance, Eq. mech, holds)
  relative to C_ring_11 at the lowest shell; nu, eta with intervals;
* errors against the reference: differences of the means, each with its standard
  error.  Where a point and the reference have packings of the same seeds (the same
  start), phi, P and z are compared seed by seed (``pairing`` = "paired": mean and
  standard error of the differences, which removes the sample-to-sample scatter they
  share), and so is each packing's own low-k power A |sigma_1(k)|^2 over the lowest
  shells (``rel_d_C11_paired``: the geometric mean of the seeds' ratios minus 1, its
  standard error by the delta method; not the mean of the ratios, which two arms of one
  distribution bias upwards by ~CV^2, ~+0.2 at N = 512); otherwise, and always for the
  ensembles' C_ring_11, as independent ensembles (sqrt(se^2 + se_ref^2), conservative).

Failed runs (a refused timestep, a blown-up run) are listed with the engine's message.
Run by rules/benchmarks.smk (``snakemake`` object); the functions work on plain paths.
"""


import json
from pathlib import Path

import numpy as np

from analysis.correlations import low_k_power
from analysis.ensemble import ensemble_dataset, pooled_correlations
from analysis.windows import FitWindows
from formats.spectrum import Spectrum, read_spectrum, read_spectrum_file
from formats.tables import save_figure, write_csv

COLUMNS = [
    "point", "x", "runs", "ok", "wall_s", "cpu_s", "peak_rss_mb", "md_steps",
    "phi", "phi_se", "phi_J", "phi_J_se", "sliding", "sliding_se", "rollbacks",
    "pressure", "pressure_se", "z", "z_se", "max_force_residual", "max_torque_residual",
    "divergence_residual", "radial_12_residual", "radial_34_residual",
    "C11_low_k", "C11_low_k_se", "C13_low_k_rel", "C13_low_k_rel_se",
    "off_diagonal_spread", "nu", "nu_low", "nu_high", "eta", "eta_low", "eta_high",
    "d_phi", "d_phi_se", "d_phi_J", "d_phi_J_se", "d_z", "d_z_se", "d_pressure", "d_pressure_se", "rel_d_C11", "rel_d_C11_se",
    "rel_d_C11_paired", "rel_d_C11_paired_se", "pairing", "wall_ratio", "failures",
]
STATE = (("packing_fraction", "phi"), ("jamming_packing_fraction", "phi_J"), ("pressure", "pressure"),
         ("coordination", "z"))


def mean_se(values: list[float]) -> tuple[float, float]:
    a = np.asarray(values, dtype=float)
    if a.size == 0:
        return np.nan, np.nan
    return float(a.mean()), float(a.std(ddof=1) / np.sqrt(a.size)) if a.size > 1 else np.nan


def load_records(paths: list[Path]) -> list[dict]:
    records = []
    for path in paths:
        record = json.loads(Path(path).read_text())
        record["folder"] = Path(path).parent
        records.append(record)
    return records


SWEEP_RESAMPLES = 400  # bootstrap resamples of a point's nu and eta: enough for intervals to ~5 %


def ensemble_numbers(records: list[dict], low_k_shells: int, windows: FitWindows, confidence: float) -> dict:
    """Low-k C_ring_11, off-diagonal spread, nu and eta from the spectra of ``records``."""
    spectra = [read_spectrum_file(r["folder"] / r["spectrum"]) for r in records]
    if len(spectra) < 3:
        return {}
    length = float(np.mean([ds.attrs["box_length"] for ds in spectra]))
    ens = ensemble_dataset(spectra, windows.nu_window(length), windows.eta_window(length),
                           radii=windows.radii(length), confidence=confidence, resamples=SWEEP_RESAMPLES)
    c, e = ens["C_radial_shell"].values, ens["C_radial_shell_error"].values
    low = slice(0, low_k_shells)
    # each packing's share of the ensemble's low-k C_ring_11 (their mean is the ensemble's):
    # its standard error from their scatter keeps the covariance of the shells, which
    # combining the shells' errors as independent would drop
    low_k_samples = pooled_correlations(spectra).per_sample_radial_shell[:, 0, 0, low].mean(axis=1)
    off = np.array([c[0, 2, 0], c[0, 3, 0], c[1, 2, 0], c[1, 3, 0]]).real
    a = ens.attrs
    c11 = float(np.mean(c[0, 0, low].real))
    return {"C11_low_k": c11,
            "C13_low_k_rel": float(np.mean(c[0, 2, low].real)) / c11,
            "C13_low_k_rel_se": float(np.sqrt(np.sum(e[0, 2, low].real ** 2)) / low_k_shells) / c11,
            "C11_low_k_se": float(low_k_samples.std(ddof=1) / np.sqrt(len(low_k_samples))),
            "off_diagonal_spread": float((off.max() - off.min()) / c[0, 0, 0].real),
            "nu": a["nu"], "nu_low": a["nu_low"], "nu_high": a["nu_high"],
            "eta": a["eta"], "eta_low": a["eta_low"], "eta_high": a["eta_high"]}


def record_spectrum(record: dict) -> Spectrum:
    """One record's spectrum (:func:`formats.spectrum.read_spectrum`), read from its file."""
    return read_spectrum(read_spectrum_file(record["folder"] / record["spectrum"]))


def sample_low_k_power(record: dict, low_k_shells: int) -> float:
    """The low-k power (:func:`analysis.correlations.low_k_power`) of one record's spectrum."""
    spectrum = record_spectrum(record)
    return low_k_power(spectrum.values, spectrum.k, spectrum.box_length, low_k_shells)


def packing_wall_seconds(record: dict) -> float:
    """Wall seconds [s] of one record's packing, summed over the processes of a resumed run
    (the packing file's own count); a failed run's last process."""
    return float(record.get("packing_wall_seconds", record["wall_seconds"]))


def point_row(name: str, x, records: list[dict], settings: dict) -> dict:
    ok = [r for r in records if r["status"] == "ok"]
    row: dict = {"point": name, "x": x, "runs": len(records), "ok": len(ok)}
    failures = sorted({r.get("error", "") for r in records if r["status"] != "ok"})
    row["failures"] = " | ".join(failures)
    row["wall_s"] = float(np.mean([packing_wall_seconds(r) for r in records]))
    # a resumed record's CPU time counts its last process; a reused packing's is unknown (null)
    whole = [r["cpu_seconds"] for r in records if not r.get("resumed") and r.get("cpu_seconds") is not None]
    row["cpu_s"] = float(np.mean(whole)) if whole else np.nan
    rss = [r["peak_rss_mb"] for r in records if r.get("peak_rss_mb") is not None]
    row["peak_rss_mb"] = float(np.max(rss)) if rss else np.nan
    if not ok:
        return row
    row["md_steps"] = float(np.mean([r["md_steps"] for r in ok]))
    row["by_seed"] = {r["seed"]: r for r in ok}
    for r in ok:
        r["low_k_power"] = sample_low_k_power(r, settings["low_k_shells"])
    for key, column in STATE:
        row[column], row[f"{column}_se"] = mean_se([r[key] for r in ok])
    row["sliding"], row["sliding_se"] = mean_se([r["sliding_fraction"] for r in ok])
    row["rollbacks"] = float(np.mean([r["rollbacks"] for r in ok]))
    for key in ("max_force_residual", "max_torque_residual", "divergence_residual", "radial_12_residual",
                "radial_34_residual"):
        row[key] = float(np.max([r[key] for r in ok]))
    row.update(ensemble_numbers(ok, settings["low_k_shells"], settings["windows"], settings["confidence"]))
    return row


def add_errors(rows: list[dict]) -> None:
    """Differences against the first row (the reference), with standard errors."""
    ref = rows[0]
    for row in rows:
        if "phi" not in row or "phi" not in ref:
            continue
        paired = set(row["by_seed"]) == set(ref["by_seed"]) and len(ref["by_seed"]) > 1
        row["pairing"] = "paired" if paired else "independent"
        for key, column in STATE:
            if paired:
                row[f"d_{column}"], row[f"d_{column}_se"] = mean_se(
                    [row["by_seed"][s][key] - ref["by_seed"][s][key] for s in ref["by_seed"]])
            else:
                row[f"d_{column}"] = row[column] - ref[column]
                row[f"d_{column}_se"] = float(np.hypot(row[f"{column}_se"], ref[f"{column}_se"]))
        if paired:
            # the geometric mean of the seeds' ratios: the mean of the ratios is biased upwards
            # by ~CV^2 for nearly independent arms (benchmarks/equivalence_table.py)
            log_mean, log_se = mean_se([np.log(row["by_seed"][s]["low_k_power"] / ref["by_seed"][s]["low_k_power"])
                                        for s in ref["by_seed"]])
            row["rel_d_C11_paired"], row["rel_d_C11_paired_se"] = np.expm1(log_mean), np.exp(log_mean) * log_se
        if "C11_low_k" in row and "C11_low_k" in ref:
            row["rel_d_C11"] = row["C11_low_k"] / ref["C11_low_k"] - 1
            row["rel_d_C11_se"] = float(np.hypot(row["C11_low_k_se"] / ref["C11_low_k"],
                                                 row["C11_low_k"] * ref["C11_low_k_se"] / ref["C11_low_k"] ** 2))
    for row in rows:
        row["wall_ratio"] = row["wall_s"] / ref["wall_s"]


def sweep_rows(records: list[dict], points: list[str], xs: list, settings: dict, compare: bool = True) -> list[dict]:
    """One row per point; with ``compare``, its errors against the first (the reference)."""
    by_point = {p: [r for r in records if r["folder"].name == p] for p in points}
    rows = [point_row(p, x, by_point[p], settings) for p, x in zip(points, xs, strict=True)]
    if compare:
        add_errors(rows)
    for row in rows:
        row.pop("by_seed", None)  # the records themselves stay in runs/
    return rows


DEVIATIONS = (("d_phi", r"$\Delta\phi$"), ("d_z", r"$\Delta z$"),
              ("rel_d_C11", r"$\Delta\mathring{C}_{11}/\mathring{C}_{11}$ (low $k$)"))


def plot_deviations(axes, rows: list[dict]) -> None:
    """Signed deviations from the reference against the cost, one panel per quantity."""
    good = [r for r in rows if r.get("ok") and np.isfinite(r.get("d_phi", np.nan))]
    walls = [r["wall_s"] for r in good]
    for ax, (key, label) in zip(axes, DEVIATIONS, strict=True):
        pts = [r for r in good if np.isfinite(r.get(key, np.nan))]
        ax.axhline(0.0, color="0.6", lw=0.8)
        ax.errorbar([r["wall_s"] for r in pts], [r[key] for r in pts], yerr=[r[f"{key}_se"] for r in pts],
                    fmt="o", ms=4, capsize=2, mfc="none")
        ax.set_ylabel(label, fontsize=8)
        ax.tick_params(labelsize=7)
    for r in good:
        axes[0].annotate(r["point"], (r["wall_s"], r["d_phi"]), fontsize=6, xytext=(3, 3), textcoords="offset points")
    if walls and max(walls) / min(walls) > 3:
        from analysis.figures.common import log_axis

        axes[-1].set_xscale("log")
        log_axis(axes[-1].xaxis)  # labels at 1, 2, 5 x 10^n: a short log axis may hold no decade
    axes[-1].set_xlabel("wall time per packing [s] (one core)", fontsize=8)
    axes[0].set_title(f"deviation from {rows[0]['point']} (reference); bars: standard errors", fontsize=8)


def plot_right(ax, rows: list[dict], sweep: str) -> None:
    """Balance violations against the tolerance, or nu with its interval for each point."""
    ok_rows = [r for r in rows if r.get("ok")]
    if sweep == "tolerance":
        for key, marker in (("max_force_residual", "o"), ("radial_12_residual", "s"), ("radial_34_residual", "^"),
                            ("off_diagonal_spread", "x")):
            ax.loglog([r["x"] for r in ok_rows], [max(abs(r.get(key, np.nan)), 1e-17) for r in ok_rows],
                      marker + "-", mfc="none", label=key.replace("_", " "))
        ax.set_xlabel("final_force_tolerance")
        ax.set_ylabel("residual / balance violation")
        ax.legend(fontsize=7)
        return
    xs = np.arange(len(ok_rows))
    nu = np.array([r.get("nu", np.nan) for r in ok_rows])
    lo = np.array([r.get("nu_low", np.nan) for r in ok_rows])
    hi = np.array([r.get("nu_high", np.nan) for r in ok_rows])
    ax.errorbar(xs, nu, yerr=[nu - lo, hi - nu], fmt="o", capsize=3)
    ax.set_xticks(xs, [r["point"] for r in ok_rows], rotation=30, fontsize=6, ha="right")
    ax.set_ylabel(r"$\nu$ (95% interval)")
    failed = [r["point"] for r in rows if not r.get("ok")]
    ax.set_title("no packing: " + ", ".join(failed) if failed else "", fontsize=7)


def plot_states(rows: list[dict], sweep: str, stem: Path) -> None:
    """Points that are other physics: their final phi and z, and which gave no packing."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(8, 3.4), constrained_layout=True)
    xs = np.arange(len(rows))
    for ax, (key, label) in zip(axes, (("phi", r"$\phi$"), ("z", "$z$")), strict=True):
        ok = [i for i, r in enumerate(rows) if r.get("ok")]
        ax.errorbar(xs[ok], [rows[i][key] for i in ok], yerr=[rows[i][f"{key}_se"] for i in ok], fmt="o", capsize=3)
        ax.set_xticks(xs, [r["point"] + ("" if r.get("ok") else "\n(no packing)") for r in rows], rotation=30,
                      fontsize=7, ha="right")
        ax.set_ylabel(label)
    axes[0].set_title(f"{sweep}: final state; bars: standard errors over seeds", fontsize=8)
    save_figure(fig, stem)


def plot(rows: list[dict], sweep: str, stem: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = plt.figure(figsize=(9, 4.8), constrained_layout=True)
    left, right = fig.subfigures(1, 2, width_ratios=[1.1, 1])
    plot_deviations(left.subplots(len(DEVIATIONS), 1, sharex=True), rows)
    plot_right(right.subplots(), rows, sweep)
    save_figure(fig, stem)


def main(snakemake) -> None:
    records = load_records(snakemake.input.records)
    p = snakemake.params
    settings = {"low_k_shells": p.low_k_shells, "confidence": p.confidence,
                "windows": FitWindows(tuple(p.nu_shells), tuple(p.eta_window_fraction), p.radii)}
    rows = sweep_rows(records, list(p.points), list(p.x), settings, compare=p.compare)
    write_csv(rows, COLUMNS, Path(snakemake.output.table))
    if p.compare:
        plot(rows, snakemake.wildcards.sweep, Path(snakemake.output.table).with_suffix(""))
    else:
        plot_states(rows, snakemake.wildcards.sweep, Path(snakemake.output.table).with_suffix(""))


if "snakemake" in globals():
    main(snakemake)  # noqa: F821
