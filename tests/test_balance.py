"""Mechanical balance in Fourier space, Eqs. (div) and (mech), on networks balanced by construction."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.linalg import null_space

from analysis.balance import balance_residuals, cartesian_tensor, radial_components
from analysis.network import ContactNetwork
from analysis.spectrum import hardy_spectrum_direct, hardy_spectrum_nufft
from engine.cell import PeriodicCell


def balanced_network(seed: int, rows: int = 6, frictional: bool = True) -> ContactNetwork:
    """Perturbed triangular lattice, contacts between neighbours, and contact forces drawn
    at random from the null space of the equilibrium matrix: every grain's force (and,
    with friction, torque tau_ij = -|r_ij| F_t / 2 on both grains) sums to zero."""
    rng = np.random.default_rng(seed)
    col, row = np.meshgrid(np.arange(rows), np.arange(rows))
    box = float(rows)  # square cell: a triangular lattice stretched to unit row spacing
    pos = np.stack([(col + 0.5 * (row % 2)).ravel(), (row * 1.0).ravel()], axis=1) + rng.normal(0, 0.05, (rows * rows, 2))
    pos = np.mod(pos, box)
    n = len(pos)
    cell = PeriodicCell.square(box)
    pairs = []
    for a in range(n):
        for b in range(a + 1, n):
            d = pos[a] - pos[b]
            d = cell.minimum_image(d)
            if np.hypot(*d) < 1.3:
                pairs.append((a, b, d))
    nc = len(pairs)
    unknowns = 2 * nc if frictional else nc
    rows_eq = 3 * n if frictional else 2 * n
    matrix = np.zeros((rows_eq, unknowns))
    for c, (a, b, d) in enumerate(pairs):
        r = np.hypot(*d)
        nvec, tvec = d / r, np.array([-d[1], d[0]]) / r
        for node, sign in ((a, 1.0), (b, -1.0)):
            matrix[2 * node:2 * node + 2, c] += sign * nvec
            if frictional:
                matrix[2 * node:2 * node + 2, nc + c] += sign * tvec
                matrix[2 * n + node, nc + c] += -0.5 * r  # torque on both grains
    basis = null_space(matrix)
    amplitudes = basis @ rng.normal(size=basis.shape[1])
    force = np.zeros((nc, 2))
    branch = np.array([d for _, _, d in pairs])
    for c, (_, _, d) in enumerate(pairs):
        r = np.hypot(*d)
        force[c] = amplitudes[c] * d / r + (amplitudes[nc + c] * np.array([-d[1], d[0]]) / r if frictional else 0.0)
    i = np.array([a for a, _, _ in pairs])
    j = np.array([b for _, b, _ in pairs])
    return ContactNetwork(pos, i, j, branch, force, box)


@pytest.mark.parametrize("frictional", [True, False])
def test_balanced_network_satisfies_eq_div_and_eq_mech_to_roundoff(frictional):
    net = balanced_network(4, frictional=frictional)
    assert np.max(np.abs(net.net_force())) < 1e-12 * np.max(np.abs(net.force))
    spec = hardy_spectrum_direct(net, 12)
    residuals = balance_residuals(spec)
    assert residuals.divergence < 1e-13
    assert residuals.radial_12 < 1e-13
    assert residuals.radial_34 < 1e-13
    fast = balance_residuals(hardy_spectrum_nufft(net, 12, 1e-12))
    assert max(fast.divergence, fast.radial_12, fast.radial_34) < 1e-11
    if not frictional:  # central forces: symmetric stress, no sigma4
        assert np.max(np.abs(spec.values[3])) < 1e-14 * np.max(np.abs(spec.values))
    else:
        assert np.max(np.abs(spec.values[3])) > 1e-3 * np.max(np.abs(spec.values))


def test_k0_stress_is_the_virial_stress():
    net = balanced_network(5)
    spec = hardy_spectrum_direct(net, 2)
    cart = cartesian_tensor(spec.values[:, 2, 2])
    virial = -np.einsum("ca,cb->ab", net.force, net.branch) / net.area
    for name, (a, b) in {"xx": (0, 0), "xy": (0, 1), "yx": (1, 0), "yy": (1, 1)}.items():
        assert cart[name] == pytest.approx(virial[a, b], rel=1e-13, abs=1e-15)


def test_unbalanced_forces_are_detected():
    net = balanced_network(6)
    rng = np.random.default_rng(0)
    shaken = ContactNetwork(net.positions, net.contact_i, net.contact_j, net.branch,
                            net.force + 0.01 * rng.normal(size=net.force.shape) * np.abs(net.force).mean(), net.box_length)
    residuals = balance_residuals(hardy_spectrum_direct(shaken, 12))
    assert residuals.divergence > 1e-4 and residuals.radial_12 > 1e-4


def test_radial_components_along_kx_are_the_cartesian_ones():
    net = balanced_network(7)
    spec = hardy_spectrum_direct(net, 5)
    radial = radial_components(spec.values, spec.k)
    m = spec.n_max
    assert np.allclose(radial[:, m + 1:, m], spec.values[:, m + 1:, m], rtol=0, atol=1e-15)  # phi = 0
    assert np.allclose(radial[1:3, m, m + 1:], -spec.values[1:3, m, m + 1:], rtol=0, atol=1e-15)  # phi = pi/2
