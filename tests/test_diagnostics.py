"""Diagnostics of an apparent anomaly (analysis.diagnostics): the longitudinal part that
residual forces add to C_ring_11, the balance check C_ring_11 = C_ring_12, and the spread
of the samples' pressures that would bring the paper's eta to 1; on spectra and V_P of
known answer, and on a real packing made unbalanced."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from analysis.balance import polar_angle_grid, stress_divergence
from analysis.diagnostics import eta_with_floor, longitudinal_amplitude, pressure_spread_for_eta
from analysis.ensemble import ensemble_dataset
from analysis.network import ContactNetwork, network_from_dataset
from analysis.spectrum import hardy_spectrum_direct, net_force_spectrum
from analysis.spectrum_file import checked_spectrum_dataset
from analysis.synthetic import hermitian_noise
from engine.cell import PeriodicCell
from formats.spectrum import Spectrum

BOX, N_MAX, SAMPLES = 20.0, 6, 24


def spectra_with_residual_forces(rng, d_scale: float, boxes: np.ndarray | None = None):
    """S spectra whose radial components are sigma_ring_1 = s + d/2, sigma_ring_2 = s - d/2
    (s, d, sigma_ring_3 = sigma_ring_4 independent Hermitian noise; d of size d_scale), with
    the net-force spectrum f = -i k d k^ that Eq. (div) gives for that d; and (s, d)."""
    n = np.arange(-N_MAX, N_MAX + 1)
    k = 2 * np.pi * n / BOX
    kx, ky, phi = polar_angle_grid(k)
    kabs = np.hypot(kx, ky)
    shape = (SAMPLES, len(k), len(k))
    s = hermitian_noise(rng, shape) / BOX
    d = d_scale * hermitian_noise(rng, shape) / BOX
    d[:, N_MAX, N_MAX] = 0.0
    s[:, N_MAX, N_MAX] = 10.0 + 0.2 * rng.normal(size=SAMPLES)
    shear = hermitian_noise(rng, shape) / BOX
    radial = np.stack([s + d / 2, s - d / 2, shear, shear], axis=1)
    c, sn = np.cos(2 * phi), np.sin(2 * phi)
    cartesian = radial.copy()  # the inverse of Eq. (cstors): D^k is a rotation of components 2, 3
    cartesian[:, 1] = c * radial[:, 1] - sn * radial[:, 2]
    cartesian[:, 2] = sn * radial[:, 1] + c * radial[:, 2]
    with np.errstate(invalid="ignore", divide="ignore"):
        along = np.where(kabs > 0, -1j * kabs * d, 0.0)  # k^.f = -i k d
        unit = np.stack([np.where(kabs > 0, kx / kabs, 0.0), np.where(kabs > 0, ky / kabs, 0.0)])
    force = unit[None] * along[:, None]
    if boxes is None:
        boxes = np.full(SAMPLES, BOX)
    # a cell of side L_s: the same sigma(n) and d(n) on k = 2 pi n / L_s, so f = -i k_s d k^
    out = [checked_spectrum_dataset(Spectrum(v, k * BOX / box, box), "nufft", 1e-12,
                                    {"mu": 1.0, "model": "A", "protocol": "standard", "seed": i}, 400,
                                    f * BOX / box)
           for i, (v, f, box) in enumerate(zip(cartesian, force, boxes, strict=True), start=1)]
    return out, s, d


def ensemble(spectra):
    return ensemble_dataset(spectra, nu_window=(0.3, 1.5), eta_window=(1.0, 5.0),
                            radii=np.geomspace(1.0, 5.0, 8), confidence=0.95, resamples=20)


def shell_mean_of_products(a, b):
    """Shell averages of A Re<(a - <a>)(b - <b>)*> with 1/(S - 1), as analysis.correlations."""
    n = np.arange(-N_MAX, N_MAX + 1)
    shells = np.rint(np.hypot(*np.meshgrid(n, n, indexing="ij"))).astype(int)
    ac, bc = a - a.mean(axis=0), b - b.mean(axis=0)
    product = (ac * np.conj(bc)).real.sum(axis=0) * BOX**2 / (len(a) - 1)
    return np.array([product[shells == shell].mean() for shell in range(1, N_MAX + 1)])


def test_residual_forces_add_to_c11_what_the_decomposition_says_and_leave_the_block():
    """With the same s, the pressure block is the same with residual forces as without
    (to roundoff); C_ring_11 - block is A Re<s d*> + A<|d|^2>/4; the square term computed
    from the net forces is A<|d|^2>/4; and C_11 - C_12 is A Re<s d*> + A<|d|^2>/2."""
    with_d, s, d = spectra_with_residual_forces(np.random.default_rng(3), 2.0)
    balanced, _, _ = spectra_with_residual_forces(np.random.default_rng(3), 0.0)
    a, b = ensemble(with_d), ensemble(balanced)
    np.testing.assert_allclose(a["C_pressure_block_shell"], b["C_pressure_block_shell"], rtol=1e-10)
    cross, square = shell_mean_of_products(s, d), shell_mean_of_products(d, d) / 4
    np.testing.assert_allclose(a["C11_longitudinal_shell"], cross + square, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(a["C11_residual_force_shell"], square, rtol=1e-9)
    np.testing.assert_allclose(a["C11_minus_C12_shell"], cross + 2 * square, rtol=1e-9, atol=1e-12)
    assert np.all(square > 0.2 * a["C_radial_shell"].values[0, 0])  # the test's d is large enough to matter
    np.testing.assert_allclose(b["C11_longitudinal_shell"], 0.0, atol=1e-12)
    np.testing.assert_allclose(b["C11_residual_force_shell"], 0.0, atol=1e-30)
    # balanced: C11 - C12 is roundoff, of order one standard error of itself, and 1e-12 of C11
    assert b.attrs["balance_max_z"] < 6 and b.attrs["balance_max_relative"] < 1e-12
    assert a.attrs["balance_max_z"] > 5 and a.attrs["balance_max_relative"] > 0.1


def unbalanced_network(rng, box: float, n: int = 150, contacts: int = 300) -> ContactNetwork:
    """Disks at random positions, random pairs of them in contact (branch: the minimum
    image of r_i - r_j) with random forces: far from balance."""
    positions = rng.uniform(0, box, (n, 2))
    i = rng.integers(0, n, contacts)
    j = (i + rng.integers(1, n, contacts)) % n
    branch = PeriodicCell.square(box).minimum_image(positions[i] - positions[j])
    force = rng.normal(size=(contacts, 2)) + 2.0 * branch
    return ContactNetwork(positions, i, j, branch, force, box)


def test_the_force_route_and_the_stress_route_agree_in_cells_of_different_sizes():
    """Samples whose cells differ by a few per cent (as packings at one target do): the
    square term from the net forces (each on its own cell's k, weighted by L_s/<L> as the
    stress is) is what the stress's C11 - C12 and C11 - block leave between them,
    C11_minus_C12 - C11_longitudinal = A<|d|^2>/4, to roundoff."""
    rng = np.random.default_rng(11)
    boxes = BOX * (1 + rng.uniform(-0.03, 0.03, SAMPLES))
    spectra, _, _ = spectra_with_residual_forces(rng, 1.5, boxes)
    a = ensemble(spectra)
    difference = a["C11_minus_C12_shell"].values - a["C11_longitudinal_shell"].values
    np.testing.assert_allclose(a["C11_residual_force_shell"].values, difference, rtol=1e-9)
    assert np.all(a["C11_residual_force_shell"].values > 0)
    assert a.attrs["net_force_source"].startswith("contact forces")


def test_a_spectrum_of_an_unbalanced_packing_carries_eq_div():
    """A random contact network is far from balance: its net-force spectrum from the
    contact forces equals the divergence of its stress spectrum (Eq. div), both by direct
    sum and by NUFFT, and d(k) from it equals sigma_ring_1 - sigma_ring_2 at every k != 0."""
    from analysis.balance import radial_components

    net = unbalanced_network(np.random.default_rng(5), 12.0)
    stress = hardy_spectrum_direct(net, 5)
    divergence = stress_divergence(stress)
    scale = np.abs(divergence).max()
    assert scale > 0
    np.testing.assert_allclose(net_force_spectrum(net, 5), divergence, atol=1e-12 * scale)
    np.testing.assert_allclose(net_force_spectrum(net, 5, 1e-12), divergence, atol=1e-10 * scale)
    radial = radial_components(stress.values, stress.k)
    d = longitudinal_amplitude(net_force_spectrum(net, 5), stress.k)
    nonzero = np.ones(d.shape, dtype=bool)
    nonzero[5, 5] = False  # at k = 0, sigma_1 - sigma_2 is the mean stress's anisotropy, not a residual
    np.testing.assert_allclose(d[nonzero], (radial[0] - radial[1])[nonzero], atol=1e-10 * np.abs(d).max())


def test_a_committed_packing_has_no_residual_force_spectrum():
    """A balanced reference packing: its net-force spectrum is ~1e-9 of the unbalanced
    one's scale (the balance tolerance), and a shaken copy's is not."""
    from pathlib import Path

    from formats.packing import read_packing

    path = Path(__file__).resolve().parents[1] / "results/reference/packings/frictional_A/N1024/seed1.nc"
    if not path.exists():
        pytest.skip("no committed reference packing")
    net = network_from_dataset(read_packing(path))
    shaken = replace(net, force=net.force * (1 + 0.05 * np.random.default_rng(0).normal(size=(net.n_contacts, 1))))
    balanced, unbalanced = np.abs(net_force_spectrum(net, 4)).max(), np.abs(net_force_spectrum(shaken, 4)).max()
    assert balanced < 1e-7 * unbalanced


def test_the_pressure_spread_for_eta_brings_the_log_slope_there():
    """V_P = a R^-2 (normal) on the paper's window: the returned spread s makes the log slope
    of a R^-2 + (s P)^2 exactly 1; a larger spread flattens it further; a V_P already flatter
    than 1 needs none; a non-positive V_P has no answer."""
    radii = np.geomspace(3.0, 25.0, 12)
    fluctuation = 40.0 / radii**2
    pressure = 10.0
    spread = pressure_spread_for_eta(radii, fluctuation, pressure, 1.0)
    assert 0 < spread < 1
    assert eta_with_floor(radii, fluctuation, (spread * pressure) ** 2) == pytest.approx(1.0, abs=1e-8)
    assert eta_with_floor(radii, fluctuation, (1.5 * spread * pressure) ** 2) < 1.0
    assert eta_with_floor(radii, fluctuation, 0.0) == pytest.approx(2.0, abs=1e-12)
    assert pressure_spread_for_eta(radii, radii**-0.5, pressure, 1.0) == 0.0
    assert np.isnan(pressure_spread_for_eta(radii, fluctuation, pressure, 0.0))  # no floor makes a slope 0
    assert np.isnan(pressure_spread_for_eta(radii, fluctuation - 1.0, pressure, 1.0))
    # the floor that makes the slope 1 is the one two evaluations bracket: monotone in the floor
    floors = np.geomspace(1e-4, 10.0, 30)
    slopes = [eta_with_floor(radii, fluctuation, c) for c in floors]
    assert np.all(np.diff(slopes) < 0)


def test_the_ensemble_reports_the_spread_of_its_pressures_as_its_eta_uses_it():
    """pressure_mean and pressure_spread are the samples' sigma_1(0) mean and relative
    standard deviation; the log slope of V_P_fluctuation + (spread P)^2 over the eta window
    is the ensemble's eta (the paper's estimator, V_P with its k = 0 term), and with the
    spread for eta = 1 it is 1."""
    spectra, s, _ = spectra_with_residual_forces(np.random.default_rng(8), 0.0)
    ds = ensemble(spectra)
    a = ds.attrs
    p = s[:, N_MAX, N_MAX].real
    assert a["pressure_mean"] == pytest.approx(p.mean(), rel=1e-12)
    assert a["pressure_spread"] == pytest.approx(p.std() / p.mean(), rel=1e-9)
    radii = ds["radius"].values
    inside = (radii >= a["eta_window"][0]) & (radii <= a["eta_window"][1])
    fluctuation = ds["V_P_fluctuation"].values[inside]
    floor = (a["pressure_spread"] * a["pressure_mean"]) ** 2
    assert eta_with_floor(radii[inside], fluctuation, floor) == pytest.approx(a["eta"], abs=1e-9)
    assert a["eta"] > 1  # so a larger spread is needed to bring it to 1
    needed = (a["pressure_spread_for_eta_1"] * a["pressure_mean"]) ** 2
    assert a["pressure_spread_for_eta_1"] > a["pressure_spread"]
    assert eta_with_floor(radii[inside], fluctuation, needed) == pytest.approx(1.0, abs=1e-8)
