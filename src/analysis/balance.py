"""Radial components and the mechanical-balance checks of a spectrum.

Radial components, Eqs. (stress:radial), (cstors), (Rr): with phi the polar angle of k,

    sigma_ring(k) = D^k . sigma(k),  D^k = [[1, 0, 0, 0], [0, cos 2phi, sin 2phi, 0],
                                            [0, -sin 2phi, cos 2phi, 0], [0, 0, 0, 1]].

Mechanical balance, Eq. (div): i k_b sigma_ab(k) = (1/A) sum_i e^{-ik.r_i} F_i^a, which
vanishes when every grain is balanced; in the radial frame, Eq. (mech):
sigma_ring_1 = sigma_ring_2 and sigma_ring_3 = sigma_ring_4 for all k != 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from formats.spectrum import Spectrum


def polar_angle_grid(k: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """kx, ky (broadcast as [ix, iy]) and the polar angle phi of k; phi = 0 at k = 0."""
    kx, ky = np.meshgrid(k, k, indexing="ij")
    return kx, ky, np.arctan2(ky, kx)


def rotation_matrices(k: np.ndarray) -> np.ndarray:
    """D^k of Eq. (Rr) at every wavevector of the grid, (M, M, 4, 4)."""
    _, _, phi = polar_angle_grid(k)
    c, s = np.cos(2 * phi), np.sin(2 * phi)
    d = np.zeros(phi.shape + (4, 4))
    d[..., 0, 0] = d[..., 3, 3] = 1.0
    d[..., 1, 1] = d[..., 2, 2] = c
    d[..., 1, 2] = s
    d[..., 2, 1] = -s
    return d


def radial_components(values: np.ndarray, k: np.ndarray) -> np.ndarray:
    """Radial spherical components (4, M, M) from the Cartesian ones, Eq. (cstors)."""
    _, _, phi = polar_angle_grid(k)
    c, s = np.cos(2 * phi), np.sin(2 * phi)
    out = values.copy()
    out[1] = c * values[1] + s * values[2]
    out[2] = -s * values[1] + c * values[2]
    return out


def cartesian_tensor(values: np.ndarray) -> dict[str, np.ndarray]:
    """s_xx, s_yy, s_xy, s_yx from the spherical components (inverse of Eq. stress)."""
    s1, s2, s3, s4 = values
    return {"xx": -s1 + s2, "yy": -s1 - s2, "xy": s3 + s4, "yx": s3 - s4}


@dataclass(frozen=True)
class BalanceResiduals:
    """How far a spectrum is from mechanical balance, as fractions of its scale.

    ``divergence``: max_k |i k_b sigma_ab| / (k_max max_k |sigma|);
    ``radial_12``, ``radial_34``: max_{k != 0} |sigma_ring_1 - sigma_ring_2| and
    |sigma_ring_3 - sigma_ring_4|, over max_{k != 0} |sigma|."""

    divergence: float
    radial_12: float
    radial_34: float


def stress_divergence(spectrum: Spectrum) -> np.ndarray:
    """i k_b sigma_ab(k), the left-hand side of Eq. (div), (2, M, M) complex for a = x, y."""
    kx, ky, _ = polar_angle_grid(spectrum.k)
    cart = cartesian_tensor(spectrum.values)
    return np.stack([1j * (kx * cart["xx"] + ky * cart["xy"]), 1j * (kx * cart["yx"] + ky * cart["yy"])])


def balance_residuals(spectrum: Spectrum) -> BalanceResiduals:
    """The checks of Eqs. (div) and (mech) for one spectrum."""
    kx, ky, _ = polar_angle_grid(spectrum.k)
    div_x, div_y = stress_divergence(spectrum)
    m = spectrum.n_max
    nonzero = np.ones(kx.shape, dtype=bool)
    nonzero[m, m] = False
    scale = float(np.max(np.abs(spectrum.values[:, nonzero]))) if nonzero.any() else 0.0
    if scale == 0.0:
        return BalanceResiduals(0.0, 0.0, 0.0)
    kmax = float(np.max(np.hypot(kx, ky)))
    radial = radial_components(spectrum.values, spectrum.k)
    return BalanceResiduals(
        divergence=float(np.max(np.hypot(np.abs(div_x), np.abs(div_y)))) / (kmax * scale),
        radial_12=float(np.max(np.abs(radial[0] - radial[1])[nonzero])) / scale,
        radial_34=float(np.max(np.abs(radial[2] - radial[3])[nonzero])) / scale,
    )
