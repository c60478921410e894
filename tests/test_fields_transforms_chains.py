"""Coarse-grained fields (Eq. gg), real-space transforms (Eqs. transforms, inverse:explicit), force chains."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.special import gamma, hyp1f1

from analysis.fields import coarse_grained_fields, kernel, kernel_transform
from analysis.force_chains import force_chains
from analysis.network import ContactNetwork
from analysis.spectrum import hardy_spectrum_direct, hardy_spectrum_nufft
from analysis.transforms import power_law_transform, riesz_constant, transform_function, transform_tabulated
from engine.cell import PeriodicCell
from test_balance import balanced_network


def test_kernel_integrates_to_one():
    assert kernel_transform(np.array([0.0]), 1.7)[0] == pytest.approx(1.0, abs=1e-14)
    r = np.linspace(0, 1.7, 200001)
    assert np.trapezoid(2 * np.pi * r * kernel(r, 1.7), r) == pytest.approx(1.0, abs=1e-9)


def test_field_of_one_contact_is_eq_gg():
    box, cutoff = 6.0, 1.5
    ri, r, f = np.array([2.0, 3.0]), np.array([0.6, 0.5]), np.array([1.3, 0.4])
    net = ContactNetwork(np.array([ri, ri - r]), np.array([0]), np.array([1]), r[None], f[None], box)
    fields = coarse_grained_fields(hardy_spectrum_nufft(net, 60, 1e-12), cutoff)
    assert fields.truncation < 1e-4
    s, w = np.polynomial.legendre.leggauss(4000)
    s, w = 0.5 * (s + 1), 0.5 * w
    for ix, iy in [(20, 30), (25, 25), (10, 40), (60, 60), (0, 0)]:
        x = np.array([fields.grid[ix], fields.grid[iy]])
        d = x - ri + s[:, None] * r
        d = PeriodicCell.square(box).minimum_image(d)
        line = np.sum(w * kernel(np.hypot(d[:, 0], d[:, 1]), cutoff))
        sigma = -np.outer(f, r) * line  # -(1/2) sum over both orderings
        expected = [-(sigma[0, 0] + sigma[1, 1]) / 2, (sigma[0, 0] - sigma[1, 1]) / 2,
                    (sigma[0, 1] + sigma[1, 0]) / 2, (sigma[0, 1] - sigma[1, 0]) / 2]
        scale = np.abs(fields.values).max()
        assert np.allclose(fields.values[:, ix, iy], expected, rtol=0, atol=2e-5 * scale)


def test_field_averages_to_the_mean_stress():
    net = balanced_network(3)
    spec = hardy_spectrum_direct(net, 8)
    fields = coarse_grained_fields(spec, 1.0, grid_points=40)
    assert np.allclose(fields.values.mean(axis=(1, 2)), spec.values[:, 8, 8].real, rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("m,s", [(0, -1.0), (2, -1.0), (4, -1.0), (0, -0.5), (2, 0.5), (4, -1.5)])
def test_riesz_constant_matches_webers_integral(m, s):
    # (1/2 pi) int_0^inf k^(1+s) J_m(k) dk = 2^s Gamma((m+2+s)/2) / (pi Gamma((m-s)/2))
    weber = 2**s * gamma((m + 2 + s) / 2) / (np.pi * gamma((m - s) / 2))
    assert power_law_transform(s, m, np.array([1.0]))[0] == pytest.approx(weber, rel=1e-13)


def test_riesz_constant_refuses_undefined_cases():
    with pytest.raises(ValueError):
        riesz_constant(2, -2.5)
    with pytest.raises(ValueError):
        riesz_constant(2, 2.0)


def test_gaussian_transform_m0_is_the_2d_inverse_fourier_transform():
    a = 0.7
    r = np.array([0.1, 0.5, 1.0, 2.0])
    got = transform_function(lambda k: np.exp(-0.5 * (a * k) ** 2), 0, r, k_max=12 / a)
    assert np.allclose(got, np.exp(-0.5 * (r / a) ** 2) / (2 * np.pi * a**2), rtol=1e-10, atol=0)


@pytest.mark.parametrize("m", [0, 2, 4])
@pytest.mark.parametrize("s", [-1.0, -0.4])
def test_regularised_power_law_against_closed_form(m, s):
    """k^s exp(-p k^2): (1/2pi) int k^(1+s) e^(-pk^2) J_m(kr) dk in closed form (1F1)."""
    p = 0.05
    r = np.array([0.5, 1.0, 3.0, 6.0])
    mu = 1 + s
    closed = (r**m * gamma((m + mu + 1) / 2) / (2 ** (m + 1) * p ** ((m + mu + 1) / 2) * gamma(m + 1))
              * hyp1f1((m + mu + 1) / 2, m + 1, -(r**2) / (4 * p))) / (2 * np.pi)
    got = transform_function(lambda k: k**s * np.exp(-p * k * k), m, r, k_max=40.0, intervals=8000)
    assert np.allclose(got, closed, rtol=1e-8, atol=1e-12)
    # and for r >> sqrt(p) it approaches the Riesz power law of Eq. (inverse:explicit)
    far = np.array([20.0])
    assert transform_function(lambda k: k**s * np.exp(-p * k * k), m, far, 40.0, 8000)[0] == pytest.approx(
        power_law_transform(s, m, far)[0], rel=0.02)


def test_tabulated_transform_of_shell_data():
    a, box = 1.0, 200.0
    k = 2 * np.pi * np.arange(1, 400) / box
    r = np.array([0.5, 1.0, 2.0])
    for m in (0, 2, 4):
        reference = transform_function(lambda q: np.exp(-0.5 * (a * q) ** 2), m, r, k_max=k[-1])
        got = transform_tabulated(k, np.exp(-0.5 * (a * k) ** 2), m, r)
        assert np.allclose(got, reference, rtol=1e-5, atol=1e-7)


def test_force_chains_are_the_contacts_above_the_mean():
    net = balanced_network(8)
    chains = force_chains(net)
    magnitude = np.hypot(net.force[:, 0], net.force[:, 1])
    strong = magnitude >= magnitude.mean()
    assert np.array_equal(chains.magnitude, magnitude[strong])
    assert chains.fraction == pytest.approx(strong.mean())
    assert np.allclose(chains.start - chains.end, net.branch[strong])
