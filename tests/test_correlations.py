"""Correlation matrices: estimator, radial rotation identity, size-independent normalisation."""

from __future__ import annotations

import numpy as np

from analysis.balance import rotation_matrices
from analysis.correlations import block_average, correlation_matrices, low_k_power, shell_index
from analysis.network import ContactNetwork
from analysis.spectrum import hardy_spectrum_direct, hardy_spectrum_nufft


def random_contacts(rng, box: float, density: float = 2.0) -> ContactNetwork:
    """Independent random contacts (uniform position, orientation, force): normal
    fluctuations, for which C(k) must not depend on the cell size."""
    nc = int(density * box * box)
    pos = rng.uniform(0, box, (nc, 2))
    angle = rng.uniform(0, 2 * np.pi, nc)
    branch = 0.84 * np.stack([np.cos(angle), np.sin(angle)], axis=1)
    force = rng.normal(size=(nc, 2)) + 2.0 * branch  # mostly compressive, with a mean pressure
    return ContactNetwork(pos, np.arange(nc), np.arange(nc), branch, force, box)


def test_radial_matrix_is_the_rotated_cartesian_one():
    rng = np.random.default_rng(0)
    values = np.stack([hardy_spectrum_direct(random_contacts(rng, 8.0), 5).values for _ in range(6)])
    spec_k = hardy_spectrum_direct(random_contacts(rng, 8.0), 5).k
    c = correlation_matrices(values, spec_k, 8.0)
    d = rotation_matrices(spec_k)
    rotated = np.einsum("xyab,bcxy,xydc->adxy", d, c.cartesian, d)
    assert np.allclose(rotated, c.radial, rtol=0, atol=1e-12 * np.abs(c.cartesian).max())


def test_cumulant_estimator_is_unbiased_on_gaussian_spectra():
    rng = np.random.default_rng(1)
    m, s, box = 9, 400, 10.0
    k = 2 * np.pi * np.arange(-4, 5) / box
    true = 0.7 / box**2  # per-component variance of sigma at k != 0 (white, independent)
    values = np.sqrt(true / 2) * (rng.normal(size=(s, 4, m, m)) + 1j * rng.normal(size=(s, 4, m, m))) + 5.0
    c = correlation_matrices(values, k, box)
    diagonal = np.array([c.cartesian_shell[a, a] for a in range(4)])
    assert np.allclose(diagonal, 0.7, rtol=0.1)
    assert np.all(np.abs(diagonal - 0.7) < 5 * np.array([c.cartesian_shell_error[a, a] for a in range(4)]))
    assert np.all(np.abs(c.cartesian_shell[0, 1]) < 5 * c.cartesian_shell_error[0, 1])


def test_normal_fluctuations_give_a_size_independent_c11():
    """C_11 at the same k = (2 pi / 12) (1, 0) and (2, 0) in cells of side 12 and 24."""
    rng = np.random.default_rng(2)
    estimates = {}
    for box, n_max, step in ((12.0, 2, 1), (24.0, 4, 2)):
        values = np.stack([hardy_spectrum_nufft(random_contacts(rng, box), n_max, 1e-10).values for _ in range(60)])
        c = correlation_matrices(values, 2 * np.pi * np.arange(-n_max, n_max + 1) / box, box)
        matrix = c.cartesian
        for mult in (1, 2):
            n = mult * step
            axes = [(n_max + n, n_max), (n_max - n, n_max), (n_max, n_max + n), (n_max, n_max - n)]
            estimates[(box, mult)] = np.mean([matrix[0, 0][ix, iy] for ix, iy in axes])
    for mult in (1, 2):
        small, large = estimates[(12.0, mult)], estimates[(24.0, mult)]
        assert abs(small / large - 1) < 0.3, (mult, small, large)  # not a factor 4 apart


def test_block_average_is_the_mean_of_the_pressure_block():
    m = np.arange(4 * 4 * 3, dtype=float).reshape(4, 4, 3)
    assert np.allclose(block_average(m), (m[0, 0] + m[0, 1] + m[1, 0] + m[1, 1]) / 4)


def test_low_k_power_pools_the_modes_of_its_shells():
    """A sample's power over shells 1-2 is the mode-weighted mean of shell 1's and shell 2's
    alone, each A |sigma_1|^2 averaged over its own wavevectors."""
    rng = np.random.default_rng(4)
    box, n_max = 12.0, 6
    k = 2 * np.pi * np.arange(-n_max, n_max + 1) / box
    values = rng.standard_normal((4, k.size, k.size)) + 1j * rng.standard_normal((4, k.size, k.size))
    index = shell_index(k, box)
    shells = [low_k_power(values, k, box, s, s) for s in (1, 2)]
    modes = [(index == s).sum() for s in (1, 2)]
    assert shells[0] == np.mean(np.abs(values[0][index == 1]) ** 2) * box**2
    assert modes == [8, 12]  # round(|n|) = 1: the (1, 0) and (1, 1) families; 2: (2, 0) and (2, 1)
    assert np.isclose(low_k_power(values, k, box, 2), np.average(shells, weights=modes), rtol=1e-14)
