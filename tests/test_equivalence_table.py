"""The equivalence test of benchmark points (benchmarks/equivalence_table.py) on data of
known answer: two one-sided tests against declared margins."""

import importlib.util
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
    q_tost, q_two = stats.norm.ppf(0.95), stats.norm.ppf(0.975)
    assert eq.verdict(0.0, 0.01, 0.1, q_tost, q_two) == "equivalent"
    assert eq.verdict(0.05, 0.01, 0.1, q_tost, q_two) == "equivalent"  # a real difference, inside the margin
    assert eq.verdict(0.09, 0.01, 0.1, q_tost, q_two) == "different"  # 0.09 + 1.645 se > 0.1, and 0 excluded
    assert eq.verdict(0.0, 0.1, 0.1, q_tost, q_two) == "inconclusive"  # no difference seen, nor equivalence
    assert eq.verdict(float("nan"), 0.1, 0.1, q_tost, q_two) == "inconclusive"


def test_paired_differences_of_known_mean_and_scatter(eq):
    rng = np.random.default_rng(3)
    n = 16
    base = {"jamming_packing_fraction": 0.79 + 0.01 * rng.standard_normal(n),
            "packing_fraction": 0.79 + 0.01 * rng.standard_normal(n),
            "coordination": 2.8 + 0.05 * rng.standard_normal(n), "pressure": 10 + 0.2 * rng.standard_normal(n),
            "low_k_power": 50 * rng.exponential(size=n) + 1}
    shift = {"jamming_packing_fraction": 0.0, "packing_fraction": 0.0, "coordination": 0.0, "pressure": -0.3}
    other = {k: v + shift.get(k, 0.0) for k, v in base.items()}
    other["low_k_power"] = base["low_k_power"] * 1.1  # exactly +10 % in every pair
    margins = {"phi_J": 0.004, "phi": 0.004, "z": 0.1, "P": 0.25, "low_k_power": 0.25}
    rows = {r["quantity"]: r for r in eq.paired_rows("b", "a", records(other), records(base), margins, 0.05)}
    assert set(rows) == set(margins)
    assert rows["phi_J"]["difference"] == pytest.approx(0.0, abs=1e-15) and rows["phi_J"]["verdict"] == "equivalent"
    assert rows["P"]["difference"] == pytest.approx(-0.3) and rows["P"]["verdict"] == "different"
    assert rows["low_k_power"]["difference"] == pytest.approx(0.1) and rows["low_k_power"]["verdict"] == "equivalent"
    # the TOST interval is the 90 % Student t interval over the pairs
    t = stats.t(n - 1).ppf(0.95)
    assert rows["P"]["tost_high"] - rows["P"]["tost_low"] == pytest.approx(2 * t * rows["P"]["se"])
    assert rows["P"]["pairs"] == n


def test_only_shared_seeds_are_paired(eq):
    a = records({"pressure": np.array([10.0, 10.2, 9.8, 10.1])})
    b = {seed: r for seed, r in records({"pressure": np.array([10.1, 10.3, 9.9, 50.0])}).items() if seed != 4}
    (row,) = eq.paired_rows("b", "a", b, a, {"P": 0.25}, 0.05)
    assert row["pairs"] == 3 and row["difference"] == pytest.approx(0.1)


def test_pairs_needed_puts_a_zero_difference_inside_the_margin(eq):
    se, pairs, margin = 0.12, 16, 0.10
    needed = eq.pairs_needed(se, pairs, margin, 0.05)
    spread = se * np.sqrt(pairs)
    assert stats.norm.ppf(0.95) * spread / np.sqrt(needed) <= margin < stats.norm.ppf(0.95) * spread / np.sqrt(needed - 1)


def test_the_ensembles_are_compared_as_independent(eq):
    mine, theirs = {"C11_low_k": 60.0, "C11_low_k_se": 6.0, "samples": 16}, {"C11_low_k": 50.0, "C11_low_k_se": 5.0,
                                                                            "samples": 16}
    row = eq.ensemble_row("b", "a", mine, theirs, 0.25, 0.05)
    assert row["difference"] == pytest.approx(0.2)
    assert row["se"] == pytest.approx(1.2 * np.hypot(0.1, 0.1))
    assert row["verdict"] == "inconclusive"  # +20 % +- 17 %: neither inside +-25 % nor away from 0


def test_bad_margins_are_named(eq):
    assert eq.margin_problems({"phi_J": 0.004, "C11_low_k": 0.25}) == []
    problems = " | ".join(eq.margin_problems({"phiJ": 0.004, "z": -1, "P": "a lot"}))
    assert "unknown quantity 'phiJ'" in problems and "margins.z = -1 must be a number > 0" in problems
    assert "margins.P = 'a lot'" in problems
