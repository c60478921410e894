"""results/benchmarks/summary.md: every benchmark table of the target in one page.

Each CSV of the benchmark target becomes a markdown table, with the settings it was run
with (config/benchmarks.yaml).  Numbers are printed as measured, to 3-4 significant
digits; empty cells are quantities a point has not got (a failed run, too few samples).
Run by rules/benchmarks.smk (``snakemake`` object).
"""


import json
from pathlib import Path

from formats.tables import read_csv, write_text

SECTIONS = [  # (title, csv name, columns; None = all)
    ("Timestep (physical protocol fixed; reference: the smallest dt)", "timestep.csv",
     ["point", "ok", "runs", "wall_s", "md_steps", "phi", "d_phi", "d_phi_se", "z", "d_z", "d_z_se", "d_pressure",
      "d_pressure_se", "pairing", "rel_d_C11", "rel_d_C11_se", "nu", "nu_low", "nu_high", "failures"]),
    ("Timestep with the plugin's check off: where the dynamics really fail", "timestep_unchecked.csv",
     ["point", "ok", "runs", "wall_s", "phi", "d_phi", "z", "d_z", "failures"]),
    ("Compression schedule (reference: the paper's)", "schedule.csv",
     ["point", "ok", "runs", "wall_s", "wall_ratio", "md_steps", "rollbacks", "phi", "d_phi", "d_phi_se", "phi_J",
      "d_phi_J", "d_phi_J_se", "z", "d_z", "d_z_se", "sliding",
      "pressure", "d_pressure", "d_pressure_se", "pairing",
      "rel_d_C11", "rel_d_C11_se", "nu", "nu_low", "nu_high", "eta", "eta_low", "eta_high", "failures"]),
    ("Rate convergence, the paper's protocol at N = 1024 (reference: the paper's rate)", "rate.csv",
     ["point", "ok", "runs", "wall_s", "wall_ratio", "md_steps", "rollbacks", "phi_J", "d_phi_J", "d_phi_J_se", "phi",
      "d_phi", "d_phi_se", "z", "d_z", "d_z_se", "sliding", "C11_low_k", "rel_d_C11", "rel_d_C11_se", "nu", "nu_low",
      "nu_high", "failures"]),
    ("The slowest rates again at a larger N (reference: the paper's rate)", "rate",
     ["point", "ok", "runs", "wall_s", "wall_ratio", "md_steps", "rollbacks", "phi_J", "d_phi_J", "d_phi_J_se", "phi",
      "d_phi", "d_phi_se", "z", "d_z", "d_z_se", "sliding", "C11_low_k", "rel_d_C11", "rel_d_C11_se",
      "rel_d_C11_paired", "rel_d_C11_paired_se", "nu", "nu_low", "nu_high", "failures"]),
    ("Adaptive timestep against a fixed dt = 1e-4, the paper's protocol (reference: fixed)", "timestep_control",
     ["point", "ok", "runs", "wall_s", "wall_ratio", "md_steps", "rollbacks", "phi_J", "d_phi_J", "d_phi_J_se", "phi",
      "d_phi", "d_phi_se", "z", "d_z", "d_z_se", "pressure", "d_pressure", "d_pressure_se", "sliding", "pairing",
      "C11_low_k", "rel_d_C11", "rel_d_C11_se", "failures"]),
    ("The same, tested for equivalence against declared margins (TOST; config/benchmarks.yaml)",
     "equivalence_timestep_control",
     ["point", "against", "quantity", "kind", "pairs", "difference", "se", "tost_low", "tost_high", "margin",
      "verdict", "pairs_needed"]),
    ("Equilibrium tolerance against balance (Eqs. div, mech) and the off-diagonal blocks (Fig. 4)", "tolerance.csv",
     ["point", "ok", "wall_s", "md_steps", "max_force_residual", "max_torque_residual", "divergence_residual",
      "radial_12_residual", "radial_34_residual", "off_diagonal_spread", "C13_low_k_rel", "C13_low_k_rel_se",
      "d_z", "d_z_se", "d_pressure",
      "d_pressure_se", "pairing", "rel_d_C11", "rel_d_C11_se"]),
    ("Extreme but legal inputs: a valid packing or a refusal that names the cause", "extreme.csv",
     ["point", "ok", "runs", "wall_s", "md_steps", "phi", "pressure", "z", "max_force_residual", "max_torque_residual",
      "divergence_residual", "radial_12_residual", "radial_34_residual", "failures"]),
    ("One packing at the paper's scale, faithful protocol, on MPI ranks (goal: <= 1 h)", "paper_scale.csv", None),
    ("Spectrum fast path against the direct sum", "spectrum_fast_path.csv", None),
    ("Coverage of the 95 % intervals on synthetic ensembles of known law", "interval_coverage.csv",
     ["samples", "grid", "estimator", "nu", "interval", "ensembles", "coverage", "coverage_error", "mean_width",
      "estimate_mean", "estimate_spread"]),
    ("Contact law: plugin against stock gran/hertz/history, 1 rank", "throughput_1rank.csv", None),
    ("The same on several ranks", None, None),  # from the throughput_{n}ranks.csv file
    ("Interval widths against samples", None, None),  # filled from the samples_N*.csv files
    ("Large N: memory and speed of the dilute start", "large_n.csv", None),
    ("The default study by rule", "study_rules.csv", None),
]


def fmt(value: str) -> str:
    try:
        number = float(value)
    except ValueError:
        return value.replace("|", "/")
    if number != number:  # NaN
        return ""
    if number == int(number) and abs(number) < 1e7:
        return str(int(number))
    return f"{number:.4g}"


def table(path: Path, columns: list[str] | None) -> list[str]:
    rows = read_csv(path)
    if not rows:
        return ["(empty)"]
    columns = columns or list(rows[0])
    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(fmt(row.get(c, "")) for c in columns) + " |" for row in rows]
    return lines


def main(snakemake) -> None:
    folder = Path(snakemake.output[0]).parent
    lines = ["# Benchmarks: accuracy against cost, speed against the peers, stress tests", "",
             "Made by `./study.sh benchmarks` (rules/benchmarks.smk) on this machine; "
             "costs are per packing on one core unless a table says otherwise.", ""]
    for title, name, columns in SECTIONS:
        if name is None and title.startswith("The same"):
            paths = sorted(folder.glob("throughput_*ranks.csv"))
        elif name is None:
            paths = sorted(folder.glob("samples_N*.csv"))
        elif not name.endswith(".csv"):
            paths = sorted(folder.glob(f"{name}_N*.csv"), key=lambda p: int(p.stem.split("_N")[-1]))
        else:
            paths = [folder / name]
        lines += [f"## {title}", ""]
        for path in paths:
            lines += [f"`{path.name}`", "", *table(path, columns), ""]
    lines += ["## Settings", "", "```json", json.dumps(snakemake.params.bench, indent=1), "```"]
    write_text(lines, Path(snakemake.output[0]))


if "snakemake" in globals():
    main(snakemake)  # noqa: F821
