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


def test_each_lowest_shell_is_tested_alone(eq):
    """margins.shell_power gives one log-ratio row per shell up to low_k_shells: shell 1
    raised by exactly x1.3 in every pair is beyond a factor 1.25, shell 2 untouched is
    equivalent."""
    rng = np.random.default_rng(11)
    n = 20
    base = {"shell1_power": 40 * rng.exponential(size=n) + 1, "shell2_power": 40 * rng.exponential(size=n) + 1}
    other = {"shell1_power": base["shell1_power"] * 1.3, "shell2_power": base["shell2_power"].copy()}
    rows = {r["quantity"]: r for r in eq.paired_rows("b", "a", records(other), records(base), {"shell_power": 0.25},
                                                     0.05, low_k_shells=2)}
    assert set(rows) == {"shell1_power", "shell2_power"}
    assert rows["shell1_power"]["difference"] == pytest.approx(math.log(1.3))
    assert rows["shell1_power"]["verdict"] == "beyond margin"
    assert rows["shell2_power"]["verdict"] == "equivalent" and rows["shell2_power"]["margin"] == pytest.approx(
        math.log(1.25))
    assert eq.paired_rows("b", "a", records(other), records(base), {"shell_power": 0.25}, 0.05) == []  # no shells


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


@pytest.mark.parametrize("spread, margin", [(0.48, 0.10), (0.52, math.log(1.25))])
def test_pairs_needed_gives_the_power_asked_for(eq, spread, margin):
    """At pairs_needed pairs (~200, and ~48 as for the low-k power at N = 512, where the t
    quantiles matter), a true zero difference is found equivalent ~80 % of the time."""
    needed = eq.pairs_needed(spread, margin, 0.05)
    rng = np.random.default_rng(1)
    trials = 4000
    d = spread * rng.standard_normal((trials, needed))
    se = d.std(axis=1, ddof=1) / np.sqrt(needed)
    q = stats.t(needed - 1).ppf(0.95)
    found = sum(eq.verdict(m, e, margin, q) == "equivalent" for m, e in zip(d.mean(axis=1), se, strict=True))
    assert found / trials == pytest.approx(0.8, abs=0.025)
    # the fewest that reach the power: one pair fewer falls short; less scatter needs fewer
    assert eq.equivalence_power(needed - 1, spread, margin, 0.05) < 0.8 <= eq.equivalence_power(needed, spread,
                                                                                               margin, 0.05)
    assert eq.pairs_needed(spread * 0.98, margin, 0.05) < needed


def test_the_ensembles_are_compared_as_independent_on_the_log_scale(eq):
    mine, theirs = {"C11_low_k": 60.0, "C11_low_k_se": 6.0, "samples": 16}, {"C11_low_k": 50.0, "C11_low_k_se": 5.0,
                                                                            "samples": 16}
    row = eq.ensemble_row("b", "a", mine, theirs, 0.25, 0.05)
    assert row["difference"] == pytest.approx(math.log(1.2))
    assert row["se"] == pytest.approx(np.hypot(0.1, 0.1))
    # Welch-Satterthwaite: two arms of equal relative variance and 16 samples: 30 degrees of freedom
    assert row["tost_high"] - row["difference"] == pytest.approx(stats.t(30).ppf(0.95) * row["se"])
    assert row["verdict"] == "inconclusive"  # ln 1.2 +- 1.70 * 0.14: neither inside nor beyond ln 1.25
    # samples per arm: 16 per arm at this scatter would need (t + t) 0.4 sqrt(2) / ln 1.25 squared
    assert row["pairs_needed"] == eq.pairs_needed(0.4 * math.sqrt(2), math.log(1.25), 0.05)


def test_unequal_ensembles_count_samples_per_arm(eq):
    """An arm of 48 against one of 16, each of relative scatter 0.4 per sample: the need is
    for two equal arms of that scatter, not the smaller arm's count scaled."""
    mine = {"C11_low_k": 50.0, "C11_low_k_se": 50.0 * 0.4 / math.sqrt(48), "samples": 48}
    theirs = {"C11_low_k": 50.0, "C11_low_k_se": 50.0 * 0.4 / math.sqrt(16), "samples": 16}
    row = eq.ensemble_row("b", "a", mine, theirs, 0.25, 0.05)
    assert row["se"] == pytest.approx(0.4 * math.sqrt(1 / 48 + 1 / 16))
    assert row["pairs_needed"] == eq.pairs_needed(0.4 * math.sqrt(2), math.log(1.25), 0.05)
    a, b = 0.16 / 48, 0.16 / 16
    assert row["tost_high"] == pytest.approx(stats.t((a + b) ** 2 / (a**2 / 47 + b**2 / 15)).ppf(0.95) * row["se"])


def test_bad_margins_are_named(eq):
    assert eq.margin_problems({"phi_J": 0.004, "C11_low_k": 0.25, "shell_power": 0.25}) == []
    problems = " | ".join(eq.margin_problems({"phiJ": 0.004, "z": -1, "P": "a lot"}))
    assert "unknown quantity 'phiJ'" in problems and "margins.z = -1 must be a number > 0" in problems
    assert "margins.P = 'a lot'" in problems
