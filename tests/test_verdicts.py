"""The verdict rules of docs/verdicts.md on synthetic intervals of known answer."""

from __future__ import annotations

import re

import numpy as np
import pytest
import xarray as xr

from analysis.fits import paired_mean_difference
from analysis.verdicts import (
    CONTRADICTED,
    SUPPORTED,
    UNDECIDED,
    anomalous_pressure,
    difference,
    dilute_density_excess,
    exponent_near,
    identity_violations,
    leaves_nu_unchanged,
    off_diagonal_blocks_vanish,
    paired_difference,
    positive_exponent,
)


def attrs(name: str, value: float, low: float, high: float, samples: int = 16) -> dict:
    return {name: value, f"{name}_low": low, f"{name}_high": high, "n_samples": samples}


@pytest.mark.parametrize("interval,verdict", [
    ((1.0, 0.6, 1.4), SUPPORTED), ((0.1, -0.2, 0.4), CONTRADICTED), ((0.3, -0.2, 0.9), UNDECIDED),
])
def test_anomaly(interval, verdict):
    assert anomalous_pressure(attrs("nu_block", *interval), "A").verdict == verdict


@pytest.mark.parametrize("interval,verdict", [
    ((1.0, 0.7, 1.3), SUPPORTED), ((0.92, 0.88, 0.96), SUPPORTED),  # narrow and close: supported, not "excludes 1"
    ((0.2, 0.0, 0.45), CONTRADICTED), ((2.0, 1.6, 2.4), CONTRADICTED),
    ((1.0, 0.2, 1.9), UNDECIDED), ((0.5, 0.0, 1.0), UNDECIDED),  # holds 1 but also 0: no support for "about 1"
    ((1.0, -np.inf, 1.3), UNDECIDED),  # open: a grid fit at its bound
])
def test_exponent_near_is_an_equivalence_test(interval, verdict):
    assert exponent_near(attrs("nu", *interval), "nu", "ν", 1.0, "claim").verdict == verdict


def test_an_end_within_its_monte_carlo_error_of_a_threshold_decides_nothing():
    """N = 16000 model A gave nu_block's upper end 0.4998 against the threshold 0.5, with a
    Monte Carlo error of 0.004 (its spread over ten bootstrap seeds: 0.496-0.510): the
    verdict would turn on the resampling's seed.  Undecided then; decided as before where the
    error is small, or not recorded (an older ensemble file)."""
    def edge(value, low, high, name="nu_block", low_mc=0.0, high_mc=0.004):
        return {**attrs(name, value, low, high), f"{name}_low_mc": low_mc, f"{name}_high_mc": high_mc}

    near = exponent_near(edge(0.38, 0.24, 0.4998), "nu_block", "ν_block", 1.0, "claim")
    assert near.verdict == UNDECIDED and "Monte Carlo" in near.reason and "0.4998" in near.reason
    assert anomalous_pressure(edge(0.2, -0.1, 0.4998), "A").verdict == UNDECIDED
    assert anomalous_pressure(edge(0.2, 0.003, 0.4, low_mc=0.004), "A").verdict == UNDECIDED
    assert exponent_near(edge(0.38, 0.24, 0.4998, high_mc=5e-5), "nu_block", "ν_block", 1.0, "c").verdict == CONTRADICTED
    assert exponent_near(attrs("nu_block", 0.38, 0.24, 0.4998), "nu_block", "ν_block", 1.0, "c").verdict == CONTRADICTED
    assert exponent_near(edge(0.38, 0.24, 0.47), "nu_block", "ν_block", 1.0, "c").verdict == CONTRADICTED
    # a supported equivalence needs both ends clear of their thresholds
    assert exponent_near(edge(1.0, 0.503, 1.3, low_mc=0.004, high_mc=0.0), "nu_block", "ν", 1.0, "c").verdict == UNDECIDED
    assert exponent_near(edge(1.0, 0.503, 1.3, low_mc=0.001, high_mc=0.0), "nu_block", "ν", 1.0, "c").verdict == SUPPORTED
    # a contradiction from the lower end: judged on that end's error alone
    assert exponent_near(edge(2.0, 1.502, 2.4, low_mc=0.004, high_mc=0.0), "nu_block", "ν", 1.0, "c").verdict == UNDECIDED
    assert positive_exponent(edge(2.0, 0.001, 3.0, name="torque_alpha", low_mc=0.01), "torque_alpha", "α",
                             "c").verdict == UNDECIDED
    assert positive_exponent(edge(-2.0, -3.0, -0.001, name="torque_alpha", high_mc=0.01), "torque_alpha", "α",
                             "c").verdict == UNDECIDED
    assert positive_exponent(edge(-2.0, -3.0, -0.1, name="torque_alpha", high_mc=0.01), "torque_alpha", "α",
                             "c").verdict == CONTRADICTED
    # an open end (a grid fit at its bound) is never at the edge; an infinite error always is
    assert exponent_near(edge(2.5, 1.6, np.inf, low_mc=0.004, high_mc=np.inf), "nu_block", "ν", 1.0,
                         "c").verdict == CONTRADICTED
    assert exponent_near(edge(2.5, 1.6, 3.0, low_mc=np.inf), "nu_block", "ν", 1.0, "c").verdict == UNDECIDED


def test_a_paired_end_within_its_monte_carlo_error_of_its_threshold_decides_nothing():
    """The restitution test at N = 2048 gave a paired change of nu of -0.12 [-0.491, 0.19]
    against the margin 0.5, an end that ran from -0.491 to -0.523 over ten bootstrap
    seeds: undecided at the edge, as a single ensemble's end would be.  Decided where the
    error is small or not given (a 4-tuple), and the sign of a paired difference likewise."""
    restitution = leaves_nu_unchanged((-0.12, -0.491, 0.19, 8, 0.008, 0.006), "c", "a; b")
    assert restitution.verdict == UNDECIDED and "-0.4910" in restitution.reason and "0.5" in restitution.reason
    assert leaves_nu_unchanged((-0.12, -0.491, 0.19, 8, 0.001, 0.006), "c", "a; b").verdict == SUPPORTED
    assert leaves_nu_unchanged((-0.12, -0.491, 0.19, 8), "c", "a; b").verdict == SUPPORTED
    # a contradiction rests on the end nearer the margin
    assert leaves_nu_unchanged((0.8, 0.505, 1.1, 8, 0.004, 0.0), "c", "a; b").verdict == UNDECIDED
    assert leaves_nu_unchanged((0.8, 0.505, 1.1, 8, 0.0, 0.1), "c", "a; b").verdict == CONTRADICTED
    # the sign of a difference rests on the end nearer 0
    assert paired_difference((-0.2, -0.4, -0.005, 16, 0.0, 0.004), "ν", "c", -1.0).verdict == UNDECIDED
    assert paired_difference((-0.2, -0.4, -0.005, 16, 0.004, 0.0), "ν", "c", -1.0).verdict == SUPPORTED
    assert paired_difference((0.2, 0.005, 0.4, 16, 0.004, 0.0), "ν", "c", -1.0).verdict == UNDECIDED
    assert paired_difference((0.2, 0.005, 0.4, 16, 0.0, 0.004), "ν", "c", -1.0).verdict == CONTRADICTED
    assert paired_difference((-0.2, -0.4, 0.1, 16, 0.0, 0.4), "ν", "c", -1.0).verdict == UNDECIDED
    # no bootstrap interval (NaN ends) decides nothing
    nan = float("nan")
    assert paired_difference((-0.2, nan, nan, 16, nan, nan), "ν", "c", -1.0).verdict == UNDECIDED
    assert paired_difference((0.2, nan, nan, 16), "ν", "c", -1.0).verdict == UNDECIDED


def test_the_headline_says_when_a_verdict_is_undecided_at_the_edge():
    from analysis.summary import _headline
    at_edge = exponent_near({**attrs("nu_block", 0.38, 0.24, 0.4998), "nu_block_high_mc": 0.004},
                            "nu_block", "ν_block", 1.0, "claim")
    assert _headline(at_edge) == ("**undecided** (at the edge: an end of its interval lies within its Monte Carlo "
                                  "error of the threshold, see its row)")
    assert _headline(anomalous_pressure(attrs("nu_block", 0.3, -0.2, 0.9), "A")) == "**undecided**"


def test_every_unpaired_row_is_undecided_below_five_samples():
    few = 4
    assert anomalous_pressure(attrs("nu_block", 1.0, 0.6, 1.4, few), "A").verdict == UNDECIDED
    assert exponent_near(attrs("nu", 1.0, 0.9, 1.1, few), "nu", "ν", 1.0, "claim").verdict == UNDECIDED
    assert positive_exponent(attrs("torque_alpha", 2.0, 1.0, 3.0, few), "torque_alpha", "α", "c").verdict == UNDECIDED
    low, high = attrs("eta_grid", 1.0, 0.8, 1.2, few), attrs("eta_grid", 2.0, 1.8, 2.2)
    assert difference(low, high, "eta_grid", "η", "claim", -1.0).verdict == UNDECIDED
    assert off_diagonal_blocks_vanish(np.zeros((4, 4, 8)), np.ones((4, 4, 8)), 0.95, few).verdict == UNDECIDED


@pytest.mark.parametrize("interval,verdict", [((2.0, 1.0, 3.0), SUPPORTED), ((-1.0, -2, -0.1), CONTRADICTED),
                                              ((0.5, -0.5, 1.5), UNDECIDED)])
def test_positive_exponent(interval, verdict):
    assert positive_exponent(attrs("torque_alpha", *interval), "torque_alpha", "α", "claim").verdict == verdict


def test_difference_has_the_claimed_sign_only_when_its_interval_excludes_zero():
    low = attrs("eta_grid", 1.0, 0.8, 1.2)
    high = attrs("eta_grid", 2.0, 1.8, 2.2)
    assert difference(low, high, "eta_grid", "η", "claim", -1.0).verdict == SUPPORTED
    assert difference(high, low, "eta_grid", "η", "claim", -1.0).verdict == CONTRADICTED
    assert difference(low, attrs("eta_grid", 1.1, 0.7, 1.5), "eta_grid", "η", "claim", -1.0).verdict == UNDECIDED


def off_diagonal_table(rng, samples: int, shells: int, shift: float = 0.0):
    """Shell means and standard errors over ``samples`` samples of a zero-mean entry (plus
    ``shift`` at shell 3), the 13, 14, 23, 24 entries equal as Eq. (mech) makes them."""
    draws = rng.normal(size=(samples, shells))
    draws[:, 3] += shift
    mean, error = draws.mean(axis=0), draws.std(axis=0, ddof=1) / np.sqrt(samples)
    c, e = np.zeros((4, 4, shells)), np.ones((4, 4, shells))
    for a, b in [(0, 2), (0, 3), (1, 2), (1, 3)]:
        c[a, b], e[a, b] = mean, error
    return c, e


def test_off_diagonal_test_holds_the_family_wise_rate_with_few_samples():
    """Null tables of 6 samples and 16 shells (z is Student t with 5 degrees of freedom):
    the test flags 2-8 % of 400 of them, as Bonferroni at 5 % over 16 shells should (a
    normal quantile, or 64 entries counted, would flag ~40 % or ~1.2 %); a real shift of
    the mean by 4 standard deviations of a sample is caught."""
    rng = np.random.default_rng(2)
    flagged = sum(off_diagonal_blocks_vanish(*off_diagonal_table(rng, 6, 16), 0.95, 6).verdict == CONTRADICTED
                  for _ in range(400))
    assert 8 <= flagged <= 32
    assert off_diagonal_blocks_vanish(*off_diagonal_table(rng, 16, 16, shift=4.0), 0.95, 16).verdict == CONTRADICTED


def test_identities_without_torques_are_measured_against_c11():
    c = np.zeros((4, 4, 5))
    c[0, 0] = c[1, 1] = c[0, 1] = np.linspace(1, 2, 5)
    c[2, 2], c[3, 3] = 1e-30, 3e-30  # mu = 0: torque entries at round-off
    checks = identity_violations(c)
    assert checks["C11 vs C22"] == 0 and checks["C33 vs C44"] < 1e-12 and checks["C33 vs C34"] < 1e-12
    c[2, 3] = 2e-30
    assert identity_violations(c)["C33 vs C34"] < 1e-12  # against C11 where both are round-off
    c[2, 2] = c[3, 3] = c[2, 3] = 1.0
    c[2, 3] = 0.5
    assert identity_violations(c)["C33 vs C34"] == pytest.approx(0.5)


def test_paired_difference_removes_the_shared_seed_effect():
    """Pairs sharing a large per-seed offset: the paired interval is as narrow as the
    per-pair noise, and centred on the true difference."""
    rng = np.random.default_rng(2)
    seeds = range(1, 41)
    offset = {s: rng.normal(0, 5.0) for s in seeds}
    first = {s: offset[s] + 0.3 + rng.normal(0, 0.05) for s in seeds}
    second = {s: offset[s] + rng.normal(0, 0.05) for s in seeds}
    value, low, high, pairs = paired_mean_difference(first, second, 0.95, 2000)
    assert pairs == 40 and low < 0.3 < high and high - low < 0.06
    with pytest.raises(ValueError, match="shared seeds"):
        paired_mean_difference({1: 0.0}, {2: 0.0}, 0.95, 100)


@pytest.mark.parametrize("interval, pairs, verdict", [
    ((0.4, 0.25, 0.5), 8, SUPPORTED), ((0.0, -0.1, 0.1), 8, CONTRADICTED),
    ((0.02, 0.01, 0.04), 8, CONTRADICTED),  # significant but small: no excess worth the name
    ((0.1, -0.1, 0.4), 8, UNDECIDED), ((0.4, 0.25, 0.5), 3, UNDECIDED)])
def test_dilute_density_excess(interval, pairs, verdict):
    """ln S ratios: an excess must be at least 20 % (ln 1.2 = 0.18) with confidence."""
    assert dilute_density_excess((*interval, pairs), 0.7, (1, 4)).verdict == verdict


@pytest.mark.parametrize("contrast, verdict", [
    ((0.05, -0.2, 0.3, 8), SUPPORTED),  # no change of 0.5 or more
    ((0.05, 0.01, 0.1, 8), SUPPORTED),  # significant but small: no change worth the name
    ((0.1, -0.5, 0.3, 8), UNDECIDED),  # reaches a change of 0.5
    ((0.8, 0.55, 1.1, 8), CONTRADICTED),  # excludes every change below 0.5
    ((-0.9, -1.2, -0.5, 8), CONTRADICTED),
    ((0.4, 0.1, 0.7, 8), UNDECIDED),  # a change, of unknown size
    ((0.0, -0.1, 0.1, 3), UNDECIDED),  # too few pairs
    ((0.0, float("nan"), float("nan"), 8), UNDECIDED),  # no finite bootstrap draw
])
def test_leaves_nu_unchanged(contrast, verdict):
    v = leaves_nu_unchanged(contrast, "claim", "supported (a); supported (b)", subject="the damping")
    assert v.verdict == verdict
    if verdict == CONTRADICTED:
        assert "the damping changes ν" in v.reason


def synthetic_ensemble(path, samples: list, order: list[int], factor_of_k=None, seed_offset: int = 0,
                       resamples: int = 200, nu_window: tuple[float, float] = (0.3, 3.5)) -> xr.Dataset:
    """The ensemble of the synthetic spectra ``samples`` taken in ``order`` (1-based), the
    spectrum at index i given the seed i + ``seed_offset``, every stress component times
    ``factor_of_k``(|k|) where given, written to ``path`` and read back as claims_markdown
    reads it."""
    from analysis.ensemble import ensemble_dataset
    from formats.ensemble import read_ensemble
    from test_ensemble import RADII

    chosen = []
    for index in order:
        ds = samples[index - 1].copy(deep=True)
        ds.attrs["seed"] = index + seed_offset
        if factor_of_k is not None:
            k = np.hypot(*np.meshgrid(ds["kx"].values, ds["ky"].values, indexing="ij"))
            factor = factor_of_k(k)
            for var in ds.data_vars:
                if {"kx", "ky"} <= set(ds[var].dims):
                    ds[var] = ds[var] * xr.DataArray(factor, dims=("kx", "ky"))
        chosen.append(ds)
    ensemble_dataset(chosen, nu_window=nu_window, eta_window=(1.0, 4.0), radii=RADII, confidence=0.95,
                     resamples=resamples).to_netcdf(path)
    return read_ensemble(path)


def steeper_by_k(k: np.ndarray) -> np.ndarray:
    """Every stress component times |k|^(-1/2): C_ab ~ k^-1 more (k = 0 left out)."""
    return np.where(k > 0, 1.0 / np.where(k > 0, k, 1.0), 1.0) ** 0.5


def test_rolling_sensitivity_rows_pair_the_seeds(tmp_path):
    """The claims' sensitivity section on synthetic ensembles of known answer: the same
    packings stored in another seed order (paired by seed, not by position: a difference
    of exactly 0, supported); the same packings with C_11 steepened by k^-1 (nu_block
    larger by 1 in every pair: contradicted); one sharing 3 seeds (undecided: too few
    pairs), one sharing none."""
    from analysis.summary import rolling_sensitivity_lines
    from test_ensemble import spectra

    samples = spectra(8, seed=4)

    def ensemble(order: list[int], name: str, steepen: bool = False, offset: int = 0) -> xr.Dataset:
        return synthetic_ensemble(tmp_path / f"{name}.nc", samples, order, steeper_by_k if steepen else None, offset)

    reference = ensemble(list(range(1, 9)), "reference")
    lines = rolling_sensitivity_lines({"same": (ensemble(list(range(8, 0, -1)), "same"), reference, "frictional_A"),
                                       "steep": (ensemble(list(range(1, 9)), "steep", True), reference,
                                                 "frictional_A"),
                                       "few": (ensemble([1, 2, 3], "few"), reference, "frictional_A"),
                                       "none": (ensemble([1, 2], "none"), ensemble([1, 2], "other", offset=10),
                                                "x")},
                                      0.95, 200)
    rows = {line.split(":")[1].split(" against")[0].strip(): line for line in lines if line.startswith("| the rolling")}
    assert re.search(r"Δν_block = -?0\.00 \[-?0\.00, -?0\.00\] \(seed-paired, 8 pairs\)", rows["same"])
    assert "**supported**" in rows["same"] and "8 samples" in rows["same"] and "unpaired" in rows["same"]
    delta, low, high = map(float, re.search(r"Δν_block = (\S+) \[(\S+), (\S+)\] \(seed", rows["steep"]).groups())
    assert abs(delta - 1) < 0.05 and high - low < 0.1 and "**contradicted**" in rows["steep"]
    assert "3 pairs" in rows["few"] and "**undecided**" in rows["few"]
    assert "no seed the two ensembles share" in rows["none"]


def test_protocol_test_rows_pair_the_seeds_and_give_the_low_k_ratio(tmp_path):
    """The claims' "What could make ν ≈ 1" section on synthetic ensembles of known answer:
    the same packings (a choice that changes nothing: Δν = 0, supported, low-k ratio 1);
    every stress component doubled, k = 0 too (C and <P>^2 ×4: ν unchanged, supported,
    ratio over <P>^2 exactly 1); the fluctuations alone ×√2 (C ×2 at k ≠ 0, the mean
    pressure as it was: ratio 2); C_11 steepened by k^-1 (ν larger by 1 in every pair: the
    choice moves ν, contradicted)."""
    from analysis.summary import low_k_ratio, protocol_test_lines
    from test_ensemble import spectra

    samples = spectra(8, seed=5)

    def ensemble(name: str, factor_of_k=None) -> xr.Dataset:
        return synthetic_ensemble(tmp_path / f"{name}.nc", samples, list(range(1, 9)), factor_of_k)

    reference = ensemble("reference")
    same, doubled = ensemble("same"), ensemble("doubled", lambda k: np.full_like(k, 2.0))
    louder = ensemble("louder", lambda k: np.where(k > 0, np.sqrt(2.0), 1.0))
    steep = ensemble("steep", steeper_by_k)
    assert low_k_ratio(same, reference)[0] == pytest.approx(1.0, abs=1e-12)
    assert low_k_ratio(doubled, reference)[0] == pytest.approx(1.0, rel=1e-9)
    assert low_k_ratio(louder, reference)[0] == pytest.approx(2.0, rel=1e-9)
    lines = protocol_test_lines({"t_same": (same, reference, "frictional_A", "spin_drag: False"),
                                 "t_doubled": (doubled, reference, "frictional_A", "target_pressure: 100"),
                                 "t_steep": (steep, reference, "frictional_A", "relaxation: fixed")}, 0.95, 200)
    text = "\n".join(lines)
    assert "## What could make ν ≈ 1" in text
    claims = {line.split(" does not move ν")[0].strip("| "): line for line in lines
              if " does not move ν by 0.5 or more: t_" in line}
    assert "**supported**" in claims["spin_drag: False"] and "8 pairs" in claims["spin_drag: False"]
    assert "**supported**" in claims["target_pressure: 100"]
    assert "**contradicted**" in claims["relaxation: fixed"] and "the choice changes ν" in claims["relaxation: fixed"]
    ratios = {line.split("|")[1].strip(): line.split("|")[6] for line in lines if line.startswith("| t_")}
    assert ratios["t_same"].strip().startswith("1.00 ±") and ratios["t_doubled"].strip().startswith("1.00 ±")


def test_protocol_test_rows_give_each_tests_verdict_on_eta_near_one(tmp_path):
    """The third row of each test, exactly one per test: its own verdict on η ≈ 1 by
    η_grid (2 − ν_V of the power law that V_P's grid model fits over the R window).
    Synthetic spectra of normal fluctuations (η_grid ≈ 2) are contradicted; C steepened
    by k^-1 brings η_grid to 1 (supported); 3 samples are too few (undecided); the
    paper's η and the reference's η_grid with its verdict (contradicted) are in the
    measured column; an ensemble without the η attributes asks for a redraw."""
    from analysis.summary import protocol_test_lines
    from analysis.verdicts import exponent_near
    from test_ensemble import spectra

    samples = spectra(8, seed=5)
    reference = synthetic_ensemble(tmp_path / "reference.nc", samples, list(range(1, 9)))
    steep = synthetic_ensemble(tmp_path / "steep.nc", samples, list(range(1, 9)), steeper_by_k)
    assert abs(reference.attrs["eta_grid"] - 2) < 0.3 and abs(steep.attrs["eta_grid"] - 1) < 0.3
    few = synthetic_ensemble(tmp_path / "few.nc", samples, [1, 2, 3], steeper_by_k)
    lines = protocol_test_lines({"t_same": (reference, reference, "frictional_A", "spin_drag: False"),
                                 "t_steep": (steep, reference, "frictional_A", "relaxation: fixed"),
                                 "t_few": (few, reference, "frictional_A", "target_pressure: 100")}, 0.95, 200)
    eta_rows = [line for line in lines if line.startswith("| η ≈ 1 with friction")]
    rows = {re.search(r": (t_\w+), N = ", line).group(1): line for line in eta_rows}
    assert len(eta_rows) == 3 and set(rows) == {"t_same", "t_steep", "t_few"}
    assert "**contradicted**" in rows["t_same"] and "**supported**" in rows["t_steep"]
    assert "**undecided**" in rows["t_few"] and "3 samples" in rows["t_few"]
    assert all(f"frictional_A: η_grid = {reference.attrs['eta_grid']:.2f}" in row and
               row.split("frictional_A: ")[1].split(" |")[0].endswith(", contradicted") for row in eta_rows)
    for name, ds in (("t_same", reference), ("t_steep", steep)):
        a = ds.attrs
        assert f"η_grid = {a['eta_grid']:.2f} [{a['eta_grid_low']:.2f}, {a['eta_grid_high']:.2f}]" in rows[name]
        paper = exponent_near(dict(a), "eta", "η", 1.0, "")
        assert f"the paper's η (V_P with k = 0): {paper.statistic}, {paper.verdict}" in rows[name]
    stale = protocol_test_lines({"t_stale": (reference, _without_attrs(reference, "eta"), "frictional_A",
                                             "relaxation: fixed")}, 0.95, 50)
    assert any(line.startswith("| η ≈ 1 with friction") and "lacks eta (made by an older analysis)" in line
               for line in stale)


def _without_attrs(ds: xr.Dataset, *names: str) -> xr.Dataset:
    """A copy of ``ds`` without the attributes ``names`` (an ensemble of an older analysis)."""
    out = ds.copy()
    out.attrs = {key: value for key, value in ds.attrs.items() if key not in names}
    return out


def test_protocol_test_rows_give_nu_of_c11_beside_nu_block(tmp_path):
    """A test whose C_ring_11 alone is steepened by k^-1 (what residual forces do, Eq. div,
    while the block does not see them): its nu_block row is supported (Δν_block = 0), its
    row of nu of C_ring_11 says the choice moves ν by exactly 1 (contradicted), paired and
    unpaired; a test that changes nothing has both rows supported; the table gives both
    exponents."""
    from analysis.summary import protocol_test_lines
    from test_ensemble import spectra

    samples = spectra(8, seed=7)
    reference = synthetic_ensemble(tmp_path / "reference.nc", samples, list(range(1, 9)))
    unbalanced = reference.copy(deep=True)
    k = unbalanced["shell_k"].values
    unbalanced["C11_radial_per_sample"] = unbalanced["C11_radial_per_sample"] / k
    unbalanced.attrs.update({name: reference.attrs[name] + 1 for name in ("nu", "nu_low", "nu_high")})
    lines = protocol_test_lines({"t_unbalanced": (unbalanced, reference, "frictional_A", "final_state: as_relaxed"),
                                 "t_same": (reference, reference, "frictional_A", "relaxation: fixed")}, 0.95, 200)
    block = {line.split(":")[2].split(" against")[0].strip(): line for line in lines
             if " does not move ν by 0.5 or more: t_" in line}
    c11 = {line.split(":")[2].split(" against")[0].strip(): line for line in lines
           if " does not move ν of C̊₁₁ by 0.5 or more: t_" in line}
    assert set(block) == set(c11) == {"t_unbalanced", "t_same"}
    assert "**supported**" in block["t_unbalanced"] and "**supported**" in block["t_same"]
    assert "**supported**" in c11["t_same"] and "**contradicted**" in c11["t_unbalanced"]
    delta, low, high = map(float, re.search(r"Δν of C̊₁₁ = (\S+) \[(\S+), (\S+)\] \(seed", c11["t_unbalanced"]).groups())
    assert abs(delta - 1) < 1e-9 and low == pytest.approx(1, abs=1e-9) and high == pytest.approx(1, abs=1e-9)
    unpaired = float(re.search(r"unpaired: Δν of C̊₁₁ = (\S+) ", c11["t_unbalanced"]).group(1))
    assert unpaired == pytest.approx(1.0, abs=0.005)
    header = next(line for line in lines if line.startswith("| test |"))
    assert "| ν_block | ν of C̊₁₁ |" in header
    columns = len(lines[lines.index(header) + 1].split("|"))  # the |---| row: the header escapes a |
    assert all(len(line.split("|")) == columns for line in lines if line.startswith("| t_"))
    row = next(line for line in lines if line.startswith("| t_unbalanced |")).split("|")
    assert row[5].strip().startswith(f"{reference.attrs['nu'] + 1:.2f} [")
    stale = protocol_test_lines({"t_stale": (reference.drop_vars("C11_radial_per_sample"), reference, "frictional_A",
                                             "relaxation: fixed")}, 0.95, 50)
    assert any("lacks `C11_radial_per_sample`" in line and "does not move ν of C̊₁₁" in line for line in stale)


def test_claims_of_a_study_in_progress_say_which_rows_are_not_yet_run(tmp_path):
    """claims_markdown with the frictional and frictionless roles alone (the reference's
    N = 16000 after its first step): the rows of model B and of the friction switch are
    "not yet run", naming the missing ensemble, the others have verdicts, and the header
    counts them; a comparison whose packings are not made is listed as such; paper_verdicts
    gives the same rows for the roles present as with all."""
    from analysis.summary import claims_markdown
    from analysis.verdicts import NOT_YET, paper_verdicts
    from test_ensemble import spectra

    path = tmp_path / "frictional.nc"
    ds = synthetic_ensemble(path, spectra(8, seed=6), list(range(1, 9)), resamples=100)
    out = tmp_path / "claims.md"
    claims_markdown({"fA": path, "fl": path}, {"frictional": "fA", "frictionless": "fl"}, out, 0.95, None, (1, 4), 100,
                    not_yet_run={"test_dilute": "initial_packing_fraction: 0.1, against fA"})
    text = out.read_text()
    pending = text[text.index("## Comparisons not yet run at this N"):]
    assert "- test_dilute: initial_packing_fraction: 0.1, against fA" in pending
    rows = [line for line in text.splitlines() if line.startswith("| ") and "**" in line]
    missing = [line for line in rows if f"**{NOT_YET}**" in line]
    assert len(missing) == 4  # model B's two rows, the switch's two
    assert sum("no model B ensemble at this N yet" in line for line in missing) == 2
    assert sum("no friction-switch ensemble at this N yet" in line for line in missing) == 2
    assert "4 not yet run" in text and f"**{NOT_YET}** for model B" in text
    attrs = dict(ds.attrs)
    shells = (ds["C_radial_shell"].values, ds["C_radial_shell_error"].values)
    partial = paper_verdicts(attrs, None, attrs, None, shells, 0.95)
    full = paper_verdicts(attrs, attrs, attrs, attrs, shells, 0.95)
    assert [v.claim for v in partial] == [v.claim for v in full]
    for p, f in zip(partial, full, strict=True):
        assert p.verdict == NOT_YET or p == f


def test_claims_say_where_the_low_k_excess_sits_across_sizes(tmp_path):
    """claims_markdown with a smaller size beside the largest: the section gives each N's
    shell 1 over its trend, the largest N's shells below the smaller box's lowest k, and
    the comparison at that k, with the numbers of analysis.low_k on the same ensembles."""
    from analysis.low_k import (
        excess_reading,
        lowest_shells_excess,
        shell_over_band_trend,
        shell_rows,
        shells_below,
        size_comparison,
    )
    from analysis.summary import claims_markdown
    from test_ensemble import spectra

    large = spectra(8, box=48.0, n_max=24, seed=7)
    for ds in large:
        ds.attrs["n_particles"] = 900
    big = shell_rows(synthetic_ensemble(tmp_path / "big.nc", large, list(range(1, 9)), resamples=100,
                                        nu_window=(0.1, 3.5)))
    small = shell_rows(synthetic_ensemble(tmp_path / "small.nc", spectra(8, seed=8), list(range(1, 9)), resamples=100))
    out = tmp_path / "claims.md"
    claims_markdown({"fA": tmp_path / "big.nc"}, {"frictional": "fA"}, out, 0.95, None, (1, 4), 100,
                    smaller={"fA": {100: tmp_path / "small.nc"}})
    text = out.read_text()
    section = text[text.index("## Where the low-k excess sits"):].split("\n## ")[0]
    rows = {line.split("|")[2].strip(): line for line in section.splitlines() if line.startswith("| fA |")}
    assert set(rows) == {"100", "900", "900 against 100"}
    b = shells_below(big, small.shell_k[0])
    assert b >= 2
    assert lowest_shells_excess(small, 1, 0.95, 100).text() in rows["100"]
    assert lowest_shells_excess(big, 1, 0.95, 100).text() in rows["900"]
    band = (float(small.shell_k[1]), float(small.shell_k[small.window - 1]))
    for i in range(1, b + 1):
        assert f"shell {i} (k = {big.shell_k[i - 1]:.3g}) {shell_over_band_trend(big, i, band, 0.95, 100).text()}" \
            in rows["900"]
    assert f"over the trend of {b + 1}–{big.window}: {lowest_shells_excess(big, b, 0.95, 100).text()}" in rows["900"]
    c = size_comparison(big, small, 0.95, 100)
    assert (f"| {c.small_excess.text()} | {c.large_at_k0.text()} | {c.large_over_small.text()} | "
            f"{excess_reading(c)} |") in rows["900 against 100"]
