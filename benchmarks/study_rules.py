"""Where the default study spends its time: Snakemake's per-job benchmark files, by rule.

Reads the study's ``results/benchmarks/rules/{rule}/.../*.tsv`` (columns s, max_rss, cpu_time,
...; one file per job) and writes, per rule: jobs, total, mean and largest wall seconds,
total CPU seconds, largest resident memory.  The study's own wall time is estimated from
the files' end times (modification time) minus their durations, first start to last end.
It also gives the per-packing ratio of analysis (spectrum) to simulation (packing) wall
time: the analysis must never be the bottleneck.
Run by rules/benchmarks.smk (``snakemake`` object).
"""


import csv
from pathlib import Path

import numpy as np

from formats.tables import save_figure, write_csv

COLUMNS = ["rule", "jobs", "wall_total_s", "wall_mean_s", "wall_max_s", "cpu_total_s", "max_rss_mb"]


def read_job(path: Path) -> dict:
    with open(path) as handle:
        row = next(csv.DictReader(handle, delimiter="\t"))
    seconds = float(row["s"])
    return {"seconds": seconds, "cpu": float(row.get("cpu_time") or 0.0),
            "rss": float(row["max_rss"]) if row.get("max_rss") not in (None, "", "NA", "-") else np.nan,
            "end": path.stat().st_mtime}


def jobs_by_rule(rules_dir: Path, files: list[Path]) -> dict[str, list[dict]]:
    """The jobs of each rule (the first folder under ``rules_dir``); jobs without a benchmark
    file (made by a run that did not time them) are left out: ``jobs`` counts timed jobs."""
    out: dict[str, list[dict]] = {}
    for path in sorted(Path(f) for f in files):
        if not path.exists():
            print(f"no benchmark file {path}: its job is not counted")
            continue
        rule = path.relative_to(rules_dir).parts[0]
        job = read_job(path)
        job["rule"], job["key"] = rule, path.relative_to(rules_dir / rule).with_suffix("")
        out.setdefault(rule, []).append(job)
    return out


def rule_rows(jobs: dict[str, list[dict]]) -> list[dict]:
    rows = []
    for rule, items in sorted(jobs.items()):
        s = np.array([j["seconds"] for j in items])
        rows.append({"rule": rule, "jobs": len(items), "wall_total_s": float(s.sum()), "wall_mean_s": float(s.mean()),
                     "wall_max_s": float(s.max()), "cpu_total_s": float(sum(j["cpu"] for j in items)),
                     "max_rss_mb": float(np.nanmax([j["rss"] for j in items]))})
    everything = [j for items in jobs.values() for j in items]
    span = max(j["end"] for j in everything) - min(j["end"] - j["seconds"] for j in everything)
    rows.append({"rule": "study (first start to last end)", "jobs": len(everything), "wall_total_s": float(span)})
    packing = {j["key"]: j["seconds"] for j in jobs.get("packing", [])}
    ratios = [j["seconds"] / packing[j["key"]] for j in jobs.get("spectrum", []) if j["key"] in packing]
    if ratios:
        rows.append({"rule": "spectrum / packing (per packing: median, max)", "jobs": len(ratios),
                     "wall_mean_s": float(np.median(ratios)), "wall_max_s": float(np.max(ratios))})
    return rows


def plot(rows: list[dict], stem: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import NullFormatter

    per_rule = [r for r in rows if "cpu_total_s" in r and "max_rss_mb" in r]
    fig, ax = plt.subplots(figsize=(5.5, 3.2), constrained_layout=True)
    ax.barh([r["rule"] for r in per_rule], [r["wall_total_s"] for r in per_rule], color="C0")
    for i, r in enumerate(per_rule):
        ax.annotate(f"{r['jobs']} jobs, {r['wall_total_s']:.0f} s", (r["wall_total_s"], i), fontsize=7,
                    xytext=(3, -3), textcoords="offset points")
    ax.set_xscale("log")
    ax.xaxis.set_minor_formatter(NullFormatter())  # minor labels of a short log axis overlap
    ax.set_xlabel("summed wall time of the rule's jobs [s]")
    span = [r for r in rows if r["rule"].startswith("study")][0]["wall_total_s"]
    ax.set_title(f"Default study by rule (Snakemake benchmark files); study wall time {span / 60:.1f} min", fontsize=8)
    save_figure(fig, stem)


def main(snakemake) -> None:
    rows = rule_rows(jobs_by_rule(Path(snakemake.params.rules_dir), snakemake.params.files))
    write_csv(rows, COLUMNS, Path(snakemake.output.table))
    plot(rows, Path(snakemake.output.table).with_suffix(""))


if "snakemake" in globals():
    main(snakemake)  # noqa: F821
