"""Equivalence of two points of a benchmark sweep, against margins declared in its config.

"No difference detected" is not "the same": a point reproduces another when the
confidence interval of their difference lies inside a margin of what would matter, the
two one-sided tests (TOST) at level ``alpha`` each side, i.e. the (1 - 2 alpha) interval
inside (-margin, +margin).  For every pair of a sweep's points (each later point against
each earlier one; the first is the sweep's reference) and every quantity with a margin
(config/benchmarks.yaml ``timestep_control.equivalence``):

* seed-paired quantities (the same start state): phi_J, phi and z at the target and P
  (differences), and each packing's low-k power A |sigma_1(k)|^2 over the lowest shells
  (``low_k_power``: the mean log ratio of the pairs, margin ln(1 + m): a factor 1 + m
  either way) and in each of them alone (``shell1_power``, ``shell2_power``, ...: margin
  key ``shell_power``).  The log, not the mean of the ratios minus 1: a packing's low-k power
  averages few modes (CV ~0.4 at N = 512), and for two nearly independent arms
  E[X/Y] - 1 ~ CV^2 > 0 even when X and Y have one distribution, a bias as large as the
  margin; E[ln X - ln Y] = 0 then.  Mean and standard error over the pairs, Student t
  intervals with n - 1 degrees of freedom;
* the ensembles' low-k C_ring_11 (``C11_low_k``): the log of the two independent
  ensembles' ratio, its standard error from theirs (delta method; each from the scatter
  of its packings' shares, benchmarks/sweep_table.py), Student t intervals at the
  Welch-Satterthwaite degrees of freedom; margin ln(1 + m).  Independent although the
  arms share their seeds: the pairs are nearly uncorrelated, and ignoring a positive
  correlation only widens the interval.

Verdicts: ``equivalent`` (the 1 - 2 alpha interval inside the margin), ``beyond margin``
(that interval wholly outside it: the difference exceeds the margin), ``inconclusive``
(neither).  ``zero_excluded``: whether the 1 - alpha interval excludes 0 (a difference is
detected, within the margin or not).  ``pairs_needed``: the pairs (for the ensembles:
samples per arm) at which a true difference of 0 with this scatter would be found
equivalent with 80 % power (:func:`pairs_needed`, exact for normal differences).
Each row is one test: a sweep's table holds many, so one "beyond margin" or "zero
excluded" among them is to be read against their number.
Run by rules/benchmarks.smk (``snakemake`` object).
"""

import math
from functools import partial
from pathlib import Path

import numpy as np
from scipy import integrate, special, stats
from sweep_table import ensemble_numbers, load_records, mean_se, record_spectrum  # beside this script

from analysis.correlations import low_k_power
from analysis.windows import FitWindows
from formats.tables import write_csv

COLUMNS = ["point", "against", "quantity", "kind", "pairs", "difference", "se", "tost_low", "tost_high",
           "two_sided_low", "two_sided_high", "margin", "verdict", "zero_excluded", "pairs_needed"]
PAIRED = {"jamming_packing_fraction": "phi_J", "packing_fraction": "phi", "coordination": "z", "pressure": "P",
          "low_k_power": "low_k_power"}
SHELL_POWER = "shell_power"  # margin key of each lowest shell's own power, one row per shell
LOGARITHMIC = ("low_k_power", SHELL_POWER, "C11_low_k")  # compared as log ratios; their margins are relative
MIN_SEEDS = 3  # fewer pairs cannot make a Student t interval worth a verdict
POWER = 0.8  # of pairs_needed


def margin_problems(margins: dict) -> list[str]:
    """What is wrong with config ``timestep_control.equivalence.margins`` ([] if nothing):
    checked when the workflow's DAG is built, before any packing runs."""
    known = [*PAIRED.values(), SHELL_POWER, "C11_low_k"]
    problems = [f"timestep_control.equivalence.margins: unknown quantity {name!r} (known: {', '.join(known)})"
                for name in margins if name not in known]
    problems += [f"timestep_control.equivalence.margins.{name} = {value!r} must be a number > 0"
                 for name, value in margins.items() if not (isinstance(value, (int, float)) and value > 0)]
    return problems


def margin_on_test_scale(quantity: str, margin: float) -> float:
    """The margin on the scale of the test (``quantity``: its margin key): ln(1 + m) for a
    relative quantity."""
    return math.log1p(margin) if quantity in LOGARITHMIC else margin


def paired_tests(margins: dict, low_k_shells: int) -> list[tuple[str, str]]:
    """(record key, margin key) of every seed-paired test the margins ask for: the state
    quantities, the low-k power over the lowest shells, and each of those shells alone."""
    tests = [(key, quantity) for key, quantity in PAIRED.items() if quantity in margins]
    if SHELL_POWER in margins:
        tests += [(f"shell{shell}_power", SHELL_POWER) for shell in range(1, low_k_shells + 1)]
    return tests


def verdict(difference: float, se: float, margin: float, quantile_tost: float) -> str:
    """equivalent, beyond margin or inconclusive (module docstring)."""
    if not (np.isfinite(difference) and np.isfinite(se)):
        return "inconclusive"
    if abs(difference) + quantile_tost * se < margin:
        return "equivalent"
    if abs(difference) - quantile_tost * se > margin:
        return "beyond margin"
    return "inconclusive"


def equivalence_power(n: int, spread: float, margin: float, alpha: float) -> float:
    """Probability that n pairs of a true difference 0 and scatter ``spread`` (the sd of
    one pair's difference) are found equivalent: P(|mean| + t_{1-alpha} s / sqrt(n) <
    margin), exact for normal differences (the mean normal, s^2 (n-1) / spread^2 chi^2 with
    n - 1 degrees of freedom, integrated over the latter)."""
    dof = n - 1
    quantile = stats.t(dof).ppf(1 - alpha)
    reach = margin * math.sqrt(n) / spread

    def integrand(u: float) -> float:
        c = reach - quantile * math.sqrt(u / dof)
        return (2 * special.ndtr(c) - 1) * math.exp(stats.chi2.logpdf(u, dof)) if c > 0 else 0.0

    upper = min((reach / quantile) ** 2 * dof,  # beyond it c <= 0
                float(stats.chi2.isf(1e-14, dof)))  # and beyond this the chi^2 has no weight
    return float(integrate.quad(integrand, 0.0, upper, limit=200)[0])


def pairs_needed(spread: float, margin: float, alpha: float, power: float = POWER) -> int:
    """The fewest pairs (or samples per arm) at which a true difference of 0 with this
    scatter (``spread``: the standard error times the square root of the count) is found
    equivalent with probability ``power`` (:func:`equivalence_power`), from the normal
    estimate ((z_{1-alpha} + z_{1-(1-power)/2}) spread / margin)^2 upwards."""
    if spread <= 0.0:
        return MIN_SEEDS  # no scatter: any count of pairs shows it
    z = stats.norm.ppf(1 - alpha) + stats.norm.ppf(1 - (1 - power) / 2)
    n = max(MIN_SEEDS, math.ceil((z * spread / margin) ** 2))
    while n > MIN_SEEDS and equivalence_power(n - 1, spread, margin, alpha) >= power:
        n -= 1
    while equivalence_power(n, spread, margin, alpha) < power:
        n += 1
    return n


def row(point: str, against: str, quantity: str, kind: str, pairs: int, difference: float, se: float,
        margin: float, alpha: float, dof: float, spread: float | None = None) -> dict:
    """One comparison on the test's scale (``margin`` already there), intervals from Student
    t at ``dof``; ``spread`` for pairs_needed (default se sqrt(pairs))."""
    dist = stats.t(dof)
    spread = se * math.sqrt(pairs) if spread is None else spread
    q_tost, q_two = float(dist.ppf(1 - alpha)), float(dist.ppf(1 - alpha / 2))
    return {"point": point, "against": against, "quantity": quantity, "kind": kind, "pairs": pairs,
            "difference": difference, "se": se, "tost_low": difference - q_tost * se,
            "tost_high": difference + q_tost * se, "two_sided_low": difference - q_two * se,
            "two_sided_high": difference + q_two * se, "margin": margin,
            "verdict": verdict(difference, se, margin, q_tost),
            "zero_excluded": bool(np.isfinite(se) and abs(difference) > q_two * se),
            "pairs_needed": pairs_needed(spread, margin, alpha) if np.isfinite(spread) else None}


def paired_rows(point: str, against: str, mine: dict, theirs: dict, margins: dict, alpha: float,
                low_k_shells: int = 0) -> list[dict]:
    """Seed-paired comparisons of two points' records (``{seed: record}``); rows named by the
    record key's quantity (``shell1_power`` ... for the shells, up to ``low_k_shells``)."""
    seeds = sorted(set(mine) & set(theirs))
    if len(seeds) < MIN_SEEDS:
        return []
    rows = []
    for key, margin_key in paired_tests(margins, low_k_shells):
        if margin_key in LOGARITHMIC:
            differences = [math.log(mine[s][key] / theirs[s][key]) for s in seeds]
        else:
            differences = [mine[s][key] - theirs[s][key] for s in seeds]
        mean, se = mean_se(differences)
        quantity = PAIRED.get(key, key)
        rows.append(row(point, against, quantity, "paired", len(seeds), mean, se,
                        margin_on_test_scale(margin_key, margins[margin_key]), alpha, len(seeds) - 1))
    return rows


def ensemble_row(point: str, against: str, mine: dict, theirs: dict, margin: float, alpha: float) -> dict:
    """The two ensembles' low-k C_ring_11 as a log ratio (independent ensembles): standard
    error by the delta method, Welch-Satterthwaite degrees of freedom; ``pairs_needed``
    counts samples per arm, for two arms of this scatter."""
    log_ratio = math.log(mine["C11_low_k"] / theirs["C11_low_k"])
    arms = [(arm["C11_low_k_se"] / arm["C11_low_k"]) ** 2 for arm in (mine, theirs)]  # relative variances
    counts = [mine["samples"], theirs["samples"]]
    dof = sum(arms) ** 2 / sum(v**2 / (n - 1) for v, n in zip(arms, counts, strict=True))
    spread = math.sqrt(sum(v * n for v, n in zip(arms, counts, strict=True)))
    return row(point, against, "C11_low_k", "ensembles", min(counts), log_ratio, math.sqrt(sum(arms)),
               margin_on_test_scale("C11_low_k", margin), alpha, dof, spread)


def equivalence_rows(records: list[dict], points: list[str], settings: dict, margins: dict, alpha: float) -> list[dict]:
    """Every later point against every earlier one (module docstring)."""
    problems = margin_problems(margins)
    if problems:
        raise ValueError("; ".join(problems))
    by_point, ensembles = {}, {}
    for point in points:
        ok = [r for r in records if r["folder"].name == point and r["status"] == "ok"]
        for r in ok:
            spectrum = record_spectrum(r)  # read once for the low-k power and each shell's
            power = partial(low_k_power, spectrum.values, spectrum.k, spectrum.box_length)
            r["low_k_power"] = power(settings["low_k_shells"])
            for shell in range(1, settings["low_k_shells"] + 1):
                r[f"shell{shell}_power"] = power(shell, shell)
        by_point[point] = {r["seed"]: r for r in ok}
        ensembles[point] = ensemble_numbers(ok, settings["low_k_shells"], settings["windows"], settings["confidence"])
        ensembles[point]["samples"] = len(ok)
    rows = []
    for i, point in enumerate(points):
        for against in points[:i]:
            rows += paired_rows(point, against, by_point[point], by_point[against], margins, alpha,
                                settings["low_k_shells"])
            if "C11_low_k" in margins and "C11_low_k" in ensembles[point] and "C11_low_k" in ensembles[against]:
                rows.append(ensemble_row(point, against, ensembles[point], ensembles[against],
                                         margins["C11_low_k"], alpha))
    return rows


def main(snakemake) -> None:
    p = snakemake.params
    settings = {"low_k_shells": p.low_k_shells, "confidence": p.confidence,
                "windows": FitWindows(tuple(p.nu_shells), tuple(p.eta_window_fraction), p.radii)}
    rows = equivalence_rows(load_records(snakemake.input.records), list(p.points), settings, dict(p.margins),
                            float(p.alpha))
    write_csv(rows, COLUMNS, Path(snakemake.output[0]))


if "snakemake" in globals():
    main(snakemake)  # noqa: F821
