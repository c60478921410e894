"""The equivalence test of benchmark points (benchmarks/equivalence_table.py) on data of
known answer: two one-sided tests against declared margins."""

import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy import stats

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def eq():
    sys.path.insert(0, str(ROOT / "benchmarks"))  # as Snakemake runs it: beside sweep_table.py
    spec = importlib.util.spec_from_file_location("equivalence_table", ROOT / "benchmarks" / "equivalence_table.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def records(values: dict[str, np.ndarray]) -> dict:
    """{seed: record} from per-quantity arrays over seeds."""
    n = len(next(iter(values.values())))
    return {seed + 1: {key: float(v[seed]) for key, v in values.items()} for seed in range(n)}


def test_the_verdicts_follow_the_intervals(eq):
    q = stats.norm.ppf(0.95)
    assert eq.verdict(0.0, 0.01, 0.1, q) == "equivalent"
    assert eq.verdict(0.05, 0.01, 0.1, q) == "equivalent"  # a real difference, inside the margin
    assert eq.verdict(0.09, 0.01, 0.1, q) == "inconclusive"  # nonzero, but not shown inside or beyond
    assert eq.verdict(-0.2, 0.01, 0.1, q) == "beyond margin"
    assert eq.verdict(0.0, 0.1, 0.1, q) == "inconclusive"  # no difference seen, nor equivalence
    assert eq.verdict(float("nan"), 0.1, 0.1, q) == "inconclusive"


def test_paired_differences_of_known_mean_and_scatter(eq):
    rng = np.random.default_rng(3)
    n = 16
    base = {"jamming_packing_fraction": 0.79 + 0.01 * rng.standard_normal(n),
            "packing_fraction": 0.79 + 0.01 * rng.standard_normal(n),
            "coordination": 2.8 + 0.05 * rng.standard_normal(n), "pressure": 10 + 0.2 * rng.standard_normal(n),
            "low_k_power": 50 * rng.exponential(size=n) + 1}
    shift = {"jamming_packing_fraction": 0.0, "packing_fraction": 0.0, "coordination": 0.0, "pressure": -0.6}
    other = {k: v + shift.get(k, 0.0) for k, v in base.items()}
    other["low_k_power"] = base["low_k_power"] * 1.1  # exactly +10 % in every pair
    margins = {"phi_J": 0.004, "phi": 0.004, "z": 0.1, "P": 0.25, "low_k_power": 0.25}
    rows = {r["quantity"]: r for r in eq.paired_rows("b", "a", records(other), records(base), margins, 0.05)}
    assert set(rows) == set(margins)
    assert rows["phi_J"]["difference"] == pytest.approx(0.0, abs=1e-15) and rows["phi_J"]["verdict"] == "equivalent"
    assert rows["P"]["difference"] == pytest.approx(-0.6) and rows["P"]["verdict"] == "beyond margin"
    assert rows["P"]["zero_excluded"] and not rows["phi_J"]["zero_excluded"]
    # the relative quantity on the log scale: a factor 1.1 against a factor 1.25
    assert rows["low_k_power"]["difference"] == pytest.approx(math.log(1.1))
    assert rows["low_k_power"]["margin"] == pytest.approx(math.log(1.25))
    assert rows["low_k_power"]["verdict"] == "equivalent"
    # the TOST interval is the 90 % Student t interval over the pairs
    t = stats.t(n - 1).ppf(0.95)
    assert rows["P"]["tost_high"] - rows["P"]["tost_low"] == pytest.approx(2 * t * rows["P"]["se"])
    assert rows["P"]["pairs"] == n


def test_two_arms_of_one_distribution_are_not_biased_apart(eq):
    """Independent packings' low-k powers of one distribution (Gamma, CV 0.43 as measured at
    N = 512): the mean ratio minus 1 is biased by ~CV^2 / (1 - CV^2) ~ +0.22, the log ratio not."""
    rng = np.random.default_rng(7)
    shape, n = 5.5, 20000
    x, y = rng.gamma(shape, size=n), rng.gamma(shape, size=n)
    assert np.mean(x / y) - 1 == pytest.approx(1 / (shape - 1), abs=0.04)  # the bias the log avoids
    (row,) = eq.paired_rows("b", "a", records({"low_k_power": x}), records({"low_k_power": y}),
                            {"low_k_power": 0.25}, 0.05)
    assert abs(row["difference"]) < 3 * row["se"] and row["verdict"] == "equivalent"


def test_only_shared_seeds_are_paired_and_too_few_give_no_row(eq):
    a = records({"pressure": np.array([10.0, 10.2, 9.8, 10.1])})
    b = {seed: r for seed, r in records({"pressure": np.array([10.1, 10.3, 9.9, 50.0])}).items() if seed != 4}
    (row,) = eq.paired_rows("b", "a", b, a, {"P": 0.25}, 0.05)
    assert row["pairs"] == 3 and row["difference"] == pytest.approx(0.1)
    two = {seed: r for seed, r in b.items() if seed != 3}
    assert eq.paired_rows("b", "a", two, a, {"P": 0.25}, 0.05) == []


def test_pairs_needed_gives_the_power_asked_for(eq):
    """At pairs_needed pairs, a true zero difference is found equivalent ~80 % of the time."""
    se, pairs, margin = 0.12, 16, 0.10
    needed = eq.pairs_needed(se, pairs, margin, 0.05)
    spread = se * np.sqrt(pairs)
    rng = np.random.default_rng(1)
    found = 0
    trials = 2000
    for _ in range(trials):
        d = spread * rng.standard_normal(needed)
        se_d = d.std(ddof=1) / np.sqrt(needed)
        found += eq.verdict(d.mean(), se_d, margin, stats.t(needed - 1).ppf(0.95)) == "equivalent"
    assert found / trials == pytest.approx(0.8, abs=0.04)


def test_the_ensembles_are_compared_as_independent_on_the_log_scale(eq):
    mine, theirs = {"C11_low_k": 60.0, "C11_low_k_se": 6.0, "samples": 16}, {"C11_low_k": 50.0, "C11_low_k_se": 5.0,
                                                                            "samples": 16}
    row = eq.ensemble_row("b", "a", mine, theirs, 0.25, 0.05)
    assert row["difference"] == pytest.approx(math.log(1.2))
    assert row["se"] == pytest.approx(np.hypot(0.1, 0.1))
    assert row["verdict"] == "inconclusive"  # ln 1.2 +- 1.645 * 0.14: neither inside nor beyond ln 1.25


def test_bad_margins_are_named(eq):
    assert eq.margin_problems({"phi_J": 0.004, "C11_low_k": 0.25}) == []
    problems = " | ".join(eq.margin_problems({"phiJ": 0.004, "z": -1, "P": "a lot"}))
    assert "unknown quantity 'phiJ'" in problems and "margins.z = -1 must be a number > 0" in problems
    assert "margins.P = 'a lot'" in problems
