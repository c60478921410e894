"""V_P(R) against a real-space computation; exponent fits on synthetic power laws."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.stats import norm

from analysis import synthetic
from analysis.fits import (
    GRID_MODEL_BOUNDS,
    bootstrap_exponent,
    expanded_tail,
    grid_model_exponent,
    interval_mc_errors,
    paired_exponent_difference,
    percentile_interval,
    quantile_mc_error,
)
from analysis.spectrum import hardy_spectrum_nufft
from analysis.synthetic import gaussian_pressure_spectra
from analysis.variance import disk_filter, pressure_variance
from engine.cell import PeriodicCell
from test_correlations import random_contacts


def disk_pressure(network, centre: np.ndarray, radius: float) -> float:
    """(1 / pi R^2) sum_c (F.r / 2) x (fraction of the branch r_i -> r_i - r_ij inside the disk)."""
    box = network.box_length
    a = PeriodicCell.square(box).minimum_image(network.origin - centre)  # nearest image of each branch
    d = -network.branch
    qa, qb, qc = np.sum(d * d, 1), 2 * np.sum(a * d, 1), np.sum(a * a, 1) - radius**2
    disc = qb * qb - 4 * qa * qc
    root = np.sqrt(np.clip(disc, 0, None))
    s1, s2 = (-qb - root) / (2 * qa), (-qb + root) / (2 * qa)
    fraction = np.where(disc > 0, np.clip(np.minimum(s2, 1) - np.maximum(s1, 0), 0, None), 0.0)
    weight = 0.5 * np.sum(network.force * network.branch, 1)
    return float(np.sum(weight * fraction) / (np.pi * radius**2))


def test_pressure_variance_matches_real_space_circles():
    rng = np.random.default_rng(4)
    box, n_max = 10.0, 40
    nets = [random_contacts(rng, box) for _ in range(3)]
    spectra = np.stack([hardy_spectrum_nufft(n, n_max, 1e-10).values[0] for n in nets])
    k = 2 * np.pi * np.arange(-n_max, n_max + 1) / box
    radii = np.array([1.5, 3.0])
    vp = pressure_variance(spectra, k, box, radii)
    grid = (np.arange(60) + 0.5) * box / 60
    for r_index, radius in enumerate(radii):
        values = np.array([[disk_pressure(n, np.array([x, y]), radius) for x in grid for y in grid] for n in nets])
        real_space = values.var()  # over positions and samples
        assert vp.variance[r_index] == pytest.approx(real_space, rel=0.03)
        assert values.mean(axis=1) == pytest.approx(vp.mean_pressure, rel=1e-3)
        assert vp.truncation[r_index] < 0.01


def test_disk_filter():
    assert disk_filter(np.array([0.0]))[0] == 1.0
    assert disk_filter(np.array([1e-3]))[0] == pytest.approx(1 - 1e-6 / 8, rel=1e-12)


def synthetic_samples(rng, x, exponent, samples=30, noise=0.3):
    return np.exp(rng.normal(0, noise, (samples, len(x)))) * x[None, :] ** (-exponent)


@pytest.mark.parametrize("exponent", [1.0, 2.0, -0.5])
def test_fit_recovers_a_power_law(exponent):
    rng = np.random.default_rng(5)
    x = np.geomspace(0.1, 2.0, 20)
    fit = bootstrap_exponent(x, synthetic_samples(rng, x, exponent), lambda s: s.mean(axis=0), (0.1, 2.0),
                             confidence=0.95, resamples=1000)
    assert fit.low < exponent < fit.high
    assert fit.value == pytest.approx(exponent, abs=0.1)
    assert fit.high - fit.low < 0.2


def test_bootstrap_intervals_cover_the_truth_at_about_the_stated_rate():
    rng = np.random.default_rng(6)
    x = np.geomspace(0.1, 2.0, 12)
    hits = 0
    trials = 150
    for t in range(trials):
        fit = bootstrap_exponent(x, synthetic_samples(rng, x, 1.0, samples=40), lambda s: s.mean(axis=0),
                                 (0.1, 2.0), confidence=0.9, resamples=300, seed=t)
        hits += fit.low < 1.0 < fit.high
    assert 0.8 < hits / trials < 0.97  # stated 0.9


def test_expanded_tail_gives_the_student_interval_for_a_normal_statistic():
    """Phi(-sqrt(n/(n-1)) t_{n-1}(0.975)): 0.0086 for n = 10 (t_9 = 2.262, times 1.054 =
    2.384), tending to the plain 0.025 as n grows; fewer than 2 units is refused."""
    assert expanded_tail(0.95, 10) == pytest.approx(0.00856, abs=2e-5)
    assert expanded_tail(0.95, 10**6) == pytest.approx(0.025, abs=1e-5)
    assert expanded_tail(0.95, 5) < expanded_tail(0.95, 10) < expanded_tail(0.95, 20) < 0.025
    with pytest.raises(ValueError, match="at least 2"):
        expanded_tail(0.95, 1)


def test_quantile_mc_error_matches_the_spread_of_the_quantile_over_repeated_draws():
    """The Monte Carlo error of a bootstrap interval's end, estimated from one set of B
    draws, against the observed standard deviation of that quantile over 400 independent
    sets, and against the normal asymptote sqrt(q (1 - q) / B) / phi(z_q) (0.042 at
    q = 0.025, B = 4000)."""
    rng = np.random.default_rng(5)
    q, b = 0.025, 4000
    sets = rng.normal(size=(400, b))
    observed = np.quantile(sets, q, axis=1, method="inverted_cdf").std(ddof=1)
    estimates = np.array([quantile_mc_error(row, q) for row in sets])
    asymptote = np.sqrt(q * (1 - q) / b) / norm.pdf(norm.ppf(q))
    assert observed == pytest.approx(asymptote, rel=0.15)
    assert np.median(estimates) == pytest.approx(observed, rel=0.15)
    assert quantile_mc_error(rng.normal(size=4 * b), q) < 0.7 * observed  # 4x the draws: half the error
    assert quantile_mc_error(np.concatenate([np.zeros(90), np.full(10, np.inf)]), 0.95) == np.inf
    # the interval's ends are the expanded tails' quantiles (8 samples: 0.0057 and 0.9943), not the plain 0.025
    draws = rng.normal(size=b)
    tail = expanded_tail(0.95, 8)
    assert interval_mc_errors(draws, 0.95, 8) == (quantile_mc_error(draws, tail), quantile_mc_error(draws, 1 - tail))
    assert interval_mc_errors(draws, 0.95, 8)[0] > 1.3 * quantile_mc_error(draws, 0.025)


def test_percentile_interval_keeps_open_ends_open():
    """Draws at a fit's bound are infinite: an end among them is infinite, not NaN and not
    the largest finite draw (which would close the interval where the data do not)."""
    draws = np.concatenate([np.linspace(0.0, 1.0, 90), np.full(10, np.inf)])
    low, high = percentile_interval(draws, 0.95, 40)
    assert np.isfinite(low) and high == np.inf
    low, high = percentile_interval(np.linspace(0.0, 1.0, 101), 0.95, 10**6)
    assert low == pytest.approx(0.025, abs=0.011) and high == pytest.approx(0.975, abs=0.011)
    assert percentile_interval(np.full(5, np.nan), 0.95, 10) is None


def test_grid_model_fit_at_its_bound_is_open():
    """A V_P that rises faster than any exponent searched asks for nu_V below the bound: the
    estimate is -inf (only a bound), not the bound's value."""
    radii = np.geomspace(1.0, 10.0, 8)
    inside = np.ones(8, dtype=bool)

    def model(nu, mask):
        return radii[mask] ** (nu - 2.0)

    assert grid_model_exponent(model, inside, radii ** -1.0) == pytest.approx(1.0, abs=1e-4)
    assert grid_model_exponent(model, inside, radii ** (GRID_MODEL_BOUNDS[0] - 3.0)) == -np.inf
    assert grid_model_exponent(model, inside, radii ** (GRID_MODEL_BOUNDS[1] + 1.0)) == np.inf


def test_fit_window_must_hold_points():
    with pytest.raises(ValueError, match="fit window"):
        bootstrap_exponent(np.array([1.0, 2.0]), np.ones((3, 2)), lambda s: s.mean(axis=0), (5.0, 6.0),
                           confidence=0.95, resamples=100)


GRIDS = {"paper": (106.0, 64, (3.0, 25.0)), "N1024": (27.0, 32, (1.0, 6.5))}


@pytest.mark.parametrize("grid", list(GRIDS))
@pytest.mark.parametrize("nu", [0.0, 0.5, 1.0, 1.5])
def test_grid_model_recovers_nu_from_the_variance_where_the_log_slope_is_biased(grid, nu):
    """Synthetic Gaussian ensembles with C_ring_11 ~ k^-nu: nu_V (V_P^(k!=0) fitted by the grid
    model) recovers nu within its interval; the log slope of V_P misses 2 - nu by > 0.2 for
    nu >= 1 on both grids (the finite-grid bias the grid model removes)."""
    from analysis.fits import grid_model_exponent
    from analysis.variance import GridVarianceModel

    box, n_max, window = GRIDS[grid]
    rng = np.random.default_rng(int(10 * nu) + len(grid))
    sigma1, k = gaussian_pressure_spectra(rng, box, n_max, nu, samples=16)
    radii = np.geomspace(1.0, box / 4, 20)
    vp = pressure_variance(sigma1, k, box, radii)
    model = GridVarianceModel(box, n_max, radii)
    fit = bootstrap_exponent(radii, vp.per_sample, lambda rows: rows.mean(axis=0), window, sign=1.0,
                             confidence=0.95, resamples=200,
                             estimator=lambda mask, y: grid_model_exponent(model, mask, y))
    assert fit.low < nu < fit.high
    assert abs(fit.value - nu) < 0.15
    slope = bootstrap_exponent(radii, vp.per_sample, lambda rows: rows.mean(axis=0), window, confidence=0.95,
                               resamples=50)
    if nu >= 1.0:
        assert slope.value - (2 - nu) > 0.2


def grid_model_coverage(grid: str, confidence: float, ensembles: int = 40) -> int:
    """How many of ``ensembles`` synthetic ensembles (nu = 1, 10 samples, on ``grid``) have a
    ``confidence`` interval of nu_V that holds the true nu."""
    from analysis.variance import GridVarianceModel

    box, n_max, window = GRIDS[grid]
    radii = np.geomspace(1.0, box / 4, 16)
    model = GridVarianceModel(box, n_max, radii)
    rng = np.random.default_rng(11)
    hits = 0
    for _ in range(ensembles):
        sigma1, k = gaussian_pressure_spectra(rng, box, n_max, 1.0, samples=10)
        vp = pressure_variance(sigma1, k, box, radii)
        fit = bootstrap_exponent(radii, vp.per_sample, lambda rows: rows.mean(axis=0), window, sign=1.0,
                                 confidence=confidence, resamples=200,
                                 estimator=lambda mask, y: grid_model_exponent(model, mask, y),
                                 seed=int(rng.integers(1 << 30)))
        hits += fit.low < 1.0 < fit.high
    return hits


@pytest.mark.parametrize("grid", list(GRIDS))
def test_grid_model_intervals_cover_at_close_to_the_nominal_rate(grid):
    """Over 40 independent synthetic ensembles (nu = 1, 10 samples), on the paper's grid and
    N = 1024's: the 95 % interval of nu_V holds the true nu in 33-40 of them, and the 68 %
    one in 16-34: intervals far too wide would pass the first and fail the second.  Bands
    for a gross failure only (the measured coverage: the interval_coverage benchmark)."""
    assert 33 <= grid_model_coverage(grid, 0.95) <= 40
    assert 16 <= grid_model_coverage(grid, 0.68) <= 34


def test_paired_exponent_difference_cancels_what_the_pairs_share():
    """Rows sharing a per-seed factor that also tilts the spectrum (a common start state
    steepening or flattening both): the paired difference recovers nu1 - nu2 = 1 with a
    narrow interval, although each exponent alone scatters widely from seed to seed."""
    rng = np.random.default_rng(4)
    k = np.linspace(0.5, 2.0, 6)
    seeds = 12
    tilt = rng.normal(0.0, 1.0, seeds)[:, None]  # shared by the pair
    noise = lambda: np.exp(rng.normal(0.0, 0.02, (seeds, k.size)))  # noqa: E731
    first = k ** -(1.0 + tilt) * noise()
    second = k ** -(0.0 + tilt) * noise()
    value, low, high, low_mc, high_mc = paired_exponent_difference((k, first, (0.4, 2.1)), (k, second, (0.4, 2.1)),
                                                                   confidence=0.95, resamples=500)
    assert low < 1.0 < high and high - low < 0.1 and value == pytest.approx(1.0, abs=0.05)
    # the ends' Monte Carlo errors: those of order statistics of 500 draws, a few per cent
    # of the interval's width (the normal asymptote: 0.06 of a standard deviation)
    assert 0 < low_mc < 0.1 * (high - low) and 0 < high_mc < 0.1 * (high - low)
    with pytest.raises(ValueError, match="differ in number"):
        paired_exponent_difference((k, first, (0.4, 2.1)), (k, second[:5], (0.4, 2.1)), confidence=0.95,
                                   resamples=100)


def known_law_spectra(rng, grid: str, nu: float, samples: int) -> tuple[np.ndarray, np.ndarray, float]:
    """analysis.synthetic.known_law_spectra on one of GRIDS, and its L."""
    box, n_max, _ = GRIDS[grid]
    return (*synthetic.known_law_spectra(rng, box, n_max, nu, samples), box)


NU_SHELLS = {"paper": (1, 16), "N1024": (1, 6)}  # k up to ~1 on both grids, as the configs fit


@pytest.mark.parametrize("grid", list(GRIDS))
@pytest.mark.parametrize("nu", [0.0, 0.5, 1.0, 1.5])
def test_spectral_nu_recovers_the_law_of_gaussian_spectra(grid, nu):
    """nu from C_ring_11 over the lowest shells (the study's own correlation matrices and
    bootstrap) holds the true nu within its interval, on the paper's grid and N = 1024's."""
    from analysis.correlations import correlation_matrices

    rng = np.random.default_rng(100 + int(10 * nu) + len(grid))
    values, k, box = known_law_spectra(rng, grid, nu, samples=16)
    c = correlation_matrices(values, k, box)
    first, last = NU_SHELLS[grid]
    window = (c.shell_k[first - 1] * 0.999, c.shell_k[last - 1] * 1.001)
    fit = bootstrap_exponent(c.shell_k, c.per_sample_radial_shell[:, 0, 0], lambda rows: rows.mean(axis=0), window,
                             confidence=0.95, resamples=300)
    assert fit.low < nu < fit.high and abs(fit.value - nu) < 0.2


def test_spectral_nu_intervals_cover_at_close_to_the_nominal_rate_on_the_paper_grid():
    """40 synthetic ensembles (nu = 1, the paper's grid, 10 samples): the 95 % interval of
    nu holds the truth in 33-40 of them, the 68 % one in 16-34 (not far too wide either).
    Bands for a gross failure only: 40 ensembles cannot tell 0.91 from 0.95; the measured
    coverage is the interval_coverage benchmark's (docs/analysis-files.md)."""
    from analysis.correlations import correlation_matrices

    rng = np.random.default_rng(12)
    hits = {0.95: 0, 0.68: 0}
    for _ in range(40):
        values, k, box = known_law_spectra(rng, "paper", 1.0, samples=10)
        c = correlation_matrices(values, k, box)
        window = (c.shell_k[0] * 0.999, c.shell_k[15] * 1.001)
        seed = int(rng.integers(1 << 30))
        for confidence in hits:
            fit = bootstrap_exponent(c.shell_k, c.per_sample_radial_shell[:, 0, 0], lambda rows: rows.mean(axis=0),
                                     window, confidence=confidence, resamples=200, seed=seed)
            hits[confidence] += fit.low < 1.0 < fit.high
    assert 33 <= hits[0.95] <= 40 and 16 <= hits[0.68] <= 34


def test_joint_interval_of_nu_plus_eta_grid_covers_two_at_close_to_the_nominal_rate():
    """40 synthetic ensembles (C_ring_11 = k^-1, N = 1024's grid, 10 samples): the joint
    bootstrap interval of nu + eta_grid (the ensemble step's own function) holds 2 in
    33-40 of them at 95 %."""
    from analysis.correlations import correlation_matrices
    from analysis.ensemble import _nu_plus_eta_grid
    from analysis.variance import GridVarianceModel

    box, n_max, window = GRIDS["N1024"]
    radii = np.geomspace(1.0, box / 4, 16)
    model = GridVarianceModel(box, n_max, radii)
    rng = np.random.default_rng(13)
    hits = 0
    for trial in range(40):
        values, k, _ = known_law_spectra(rng, "N1024", 1.0, samples=10)
        c = correlation_matrices(values, k, box)
        vp = pressure_variance(values[:, 0], k, box, radii)
        rows = np.concatenate([vp.per_sample, vp.mean_pressure[:, None]], axis=1)
        first, last = NU_SHELLS["N1024"]
        nu_window = (c.shell_k[first - 1] * 0.999, c.shell_k[last - 1] * 1.001)
        joint = _nu_plus_eta_grid(c.shell_k, c.per_sample_radial_shell[:, 0, 0], nu_window, radii, rows, window,
                                  lambda mask, y: grid_model_exponent(model, mask, y), 0.95, 200, seed=trial)
        hits += joint["nu_plus_eta_grid_low"] < 2.0 < joint["nu_plus_eta_grid_high"]
    assert 33 <= hits <= 40


def test_nu_plus_eta_grid_holds_two_for_a_known_law_through_the_ensemble():
    """The whole ensemble step on spectra of C_ring_11 = k^-1 (N = 1024's grid): nu and
    eta_grid = 2 - nu_V each near 1; nu + eta_grid is their sum, near 2, and its joint
    bootstrap interval brackets it and is narrower than the two widths added (the two
    exponents come from the same samples and err together).  One ensemble tests the
    plumbing; how often the joint interval holds 2 is the coverage test above's."""
    from analysis.ensemble import ensemble_dataset
    from analysis.spectrum_file import checked_spectrum_dataset as spectrum_dataset
    from formats.spectrum import Spectrum

    rng = np.random.default_rng(21)
    values, k, box = known_law_spectra(rng, "N1024", 1.0, samples=16)
    spectra = [spectrum_dataset(Spectrum(v, k, box), "nufft", 1e-12, {"mu": 1.0, "model": "A", "protocol": "standard",
                                                                      "seed": s}, 1024)
               for s, v in enumerate(values, start=1)]
    _, _, window = GRIDS["N1024"]
    ds = ensemble_dataset(spectra, nu_window=(0.2, 1.45), eta_window=window, radii=np.geomspace(1.0, box / 4, 16),
                          confidence=0.95, resamples=400)
    a = ds.attrs
    assert abs(a["nu"] - 1.0) < 0.25 and abs(a["eta_grid"] - 1.0) < 0.25
    assert a["nu_plus_eta_grid"] == pytest.approx(a["nu"] + a["eta_grid"], abs=1e-9)
    assert abs(a["nu_plus_eta_grid"] - 2.0) < 0.2
    assert a["nu_plus_eta_grid_low"] < a["nu_plus_eta_grid"] < a["nu_plus_eta_grid_high"]
    joint = a["nu_plus_eta_grid_high"] - a["nu_plus_eta_grid_low"]
    assert joint < (a["nu_high"] - a["nu_low"]) + (a["eta_grid_high"] - a["eta_grid_low"])
    assert list(ds["sample_seed"].values) == list(range(1, 17))
