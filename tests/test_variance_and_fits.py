"""V_P(R) against a real-space computation; exponent fits on synthetic power laws."""

from __future__ import annotations

import numpy as np
import pytest

from analysis.fits import bootstrap_exponent
from analysis.spectrum import hardy_spectrum_nufft
from analysis.variance import disk_filter, pressure_variance
from test_correlations import random_contacts


def disk_pressure(network, centre: np.ndarray, radius: float) -> float:
    """(1 / pi R^2) sum_c (F.r / 2) x (fraction of the branch r_i -> r_i - r_ij inside the disk)."""
    box = network.box_length
    a = network.origin - centre
    a -= box * np.round(a / box)  # nearest image of each branch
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
    fit = bootstrap_exponent(x, synthetic_samples(rng, x, exponent), lambda s: s.mean(axis=0), (0.1, 2.0))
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


def test_fit_window_must_hold_points():
    with pytest.raises(ValueError, match="fit window"):
        bootstrap_exponent(np.array([1.0, 2.0]), np.ones((3, 2)), lambda s: s.mean(axis=0), (5.0, 6.0))
