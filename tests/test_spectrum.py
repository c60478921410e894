"""Hardy stress spectra, Eq. (hardy): analytic cases, the ordered-pair form, the fast path."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from analysis.network import ContactNetwork, PackingError, network_from_dataset
from analysis.spectrum import hardy_spectrum_direct, hardy_spectrum_nufft, wavenumbers

L = 10.0


def network(positions, i, j, branch, force, box=L) -> ContactNetwork:
    return ContactNetwork(np.array(positions, float), np.array(i), np.array(j), np.array(branch, float),
                          np.array(force, float), box)


def cartesian(spectrum) -> dict[str, np.ndarray]:
    """Back from (sigma1..sigma4) to s_xx, s_yy, s_xy, s_yx."""
    s1, s2, s3, s4 = spectrum.values
    return {"xx": -s1 + s2, "yy": -s1 - s2, "xy": s3 + s4, "yx": s3 - s4}


def test_single_contact_matches_the_hand_derived_spectrum():
    # particle 0 at x0, particle 1 at x0 - r (one contact along x), force F along x
    x0, a, f = np.array([3.0, 4.0]), 0.8, 2.5
    net = network([x0, x0 - [a, 0.0]], [0], [1], [[a, 0.0]], [[f, 0.0]])
    spec = hardy_spectrum_direct(net, 3)
    s = cartesian(spec)
    k = spec.k
    for ix, kx in enumerate(k):
        for iy, ky in enumerate(k):
            phase = np.exp(-1j * (kx * x0[0] + ky * x0[1]))
            branch = 1.0 if kx == 0 else (np.exp(1j * kx * a) - 1) / (1j * kx * a)
            assert s["xx"][ix, iy] == pytest.approx(-(f * a / L**2) * phase * branch, rel=1e-13, abs=1e-15)
    for name in ("yy", "xy", "yx"):
        assert np.max(np.abs(s[name])) < 1e-15
    # k = 0: the mean stress; sigma1 is the virial pressure (1/2A) F.r
    m = spec.n_max
    assert spec.values[0, m, m].real == pytest.approx(f * a / (2 * L**2), rel=1e-14)


def ordered_pair_sum(net: ContactNetwork, k: np.ndarray) -> np.ndarray:
    """Eq. (hardy) literally: (1/2A) sum over ordered pairs i != j, r_j the adjacent image."""
    m = len(k)
    out = np.zeros((2, 2, m, m), dtype=complex)
    for c in range(net.n_contacts):
        for sign in (+1, -1):  # (i, j) and (j, i)
            ri = net.positions[net.contact_i[c]] if sign > 0 else net.positions[net.contact_i[c]] - net.branch[c]
            rij, fij = sign * net.branch[c], sign * net.force[c]
            rj = ri - rij
            for ix, kx in enumerate(k):
                for iy, ky in enumerate(k):
                    kr = kx * rij[0] + ky * rij[1]
                    if abs(kr) < 1e-12:
                        factor = -np.exp(-1j * (kx * ri[0] + ky * ri[1]))
                    else:
                        factor = (np.exp(-1j * (kx * ri[0] + ky * ri[1])) - np.exp(-1j * (kx * rj[0] + ky * rj[1]))) / (1j * kr)
                    out[:, :, ix, iy] += np.outer(fij, rij) * factor / (2 * net.area)
    return out


def test_two_contacts_match_the_literal_ordered_pair_sum():
    net = network([[1.0, 2.0], [1.7, 2.3], [9.6, 2.1]], [0, 0], [1, 2],
                  [[-0.7, -0.3], [1.4, -0.1]],  # the second contact crosses the periodic boundary
                  [[-1.0, 0.4], [0.3, -2.0]])
    spec = hardy_spectrum_direct(net, 4)
    ref = ordered_pair_sum(net, spec.k)
    s = cartesian(spec)
    for name, (a, b) in {"xx": (0, 0), "xy": (0, 1), "yx": (1, 0), "yy": (1, 1)}.items():
        assert np.max(np.abs(s[name] - ref[a, b])) < 1e-14 * np.max(np.abs(ref))


def random_network(seed: int, n: int = 300, nc: int = 600, box: float = 14.0) -> ContactNetwork:
    rng = np.random.default_rng(seed)
    i = rng.integers(0, n, nc)
    j = (i + 1 + rng.integers(0, n - 1, nc)) % n
    angle = rng.uniform(0, 2 * np.pi, nc)
    length = rng.choice([0.7, 0.84, 0.98], nc)
    branch = length[:, None] * np.stack([np.cos(angle), np.sin(angle)], axis=1)
    return ContactNetwork(rng.uniform(0, box, (n, 2)), i, j, branch, rng.normal(size=(nc, 2)), box)


@pytest.mark.parametrize("tolerance", [1e-4, 1e-8, 1e-12])
@pytest.mark.parametrize("seed", [1, 2])
def test_fast_path_meets_its_tolerance(seed, tolerance):
    net = random_network(seed)
    direct = hardy_spectrum_direct(net, 24)
    fast = hardy_spectrum_nufft(net, 24, tolerance)
    error = np.max(np.abs(fast.values - direct.values)) / np.max(np.abs(direct.values))
    assert error < tolerance


def test_spectrum_of_real_stress_is_hermitian():
    spec = hardy_spectrum_direct(random_network(3), 6)
    assert np.allclose(spec.values[:, ::-1, ::-1], np.conj(spec.values), rtol=0, atol=1e-14)


def test_wavenumbers_are_the_reciprocal_lattice():
    k = wavenumbers(3, 2 * np.pi)
    assert np.array_equal(k, np.arange(-3, 4))


def dataset(**changes) -> xr.Dataset:
    ds = xr.Dataset(
        {"position": (("particle", "xy"), np.array([[1.0, 1.0], [1.8, 1.0]])),
         "contact_i": ("contact", np.array([0])), "contact_j": ("contact", np.array([1])),
         "branch": (("contact", "xy"), np.array([[-0.8, 0.0]])), "force": (("contact", "xy"), np.array([[-1.0, 0.0]]))},
        attrs={"box_length_x": 5.0, "box_length_y": 5.0})
    for name, value in changes.items():
        if name.startswith("box"):
            ds.attrs[name] = value
        else:
            ds[name] = (ds[name].dims, value)
    return ds


@pytest.mark.parametrize("changes,message", [
    ({"box_length_y": 6.0}, "not square"),
    ({"force": np.array([[np.nan, 0.0]])}, "force has NaN"),
    ({"contact_j": np.array([2])}, "outside"),
    ({"box_length_x": 1.5, "box_length_y": 1.5}, "outside the cell"),
    ({"branch": np.array([[-0.7, 0.1]])}, "minimum image"),
])
def test_bad_packings_are_refused(changes, message):
    network_from_dataset(dataset())  # the unchanged one is fine
    with pytest.raises(PackingError, match=message):
        network_from_dataset(dataset(**changes))


def test_packing_without_contacts_is_refused():
    ds = dataset().isel(contact=slice(0, 0))
    with pytest.raises(PackingError, match="no contacts"):
        network_from_dataset(ds)
