"""Coarse-grained stress fields in real space, Eq. (gg), for Fig. 1.

sigma_a(r) = -(1/2) sum_{i != j} F r int_0^1 ds phi(r - r_i + s r_ij) is the convolution of
Hardy's stress with phi, so its Fourier coefficients are sigma_a(k) phi_hat(k), with
sigma_a(k) of Eq. (hardy) and phi_hat(k) = int phi(r) e^{-ik.r} d^2r (phi_hat(0) = 1).  For
the paper's kernel phi(r) = 15/(8 pi r_c^2) (1 - (r/r_c)^4)^2 (r < r_c),

    phi_hat(k) = 2 pi int_0^{r_c} phi(r) J_0(k r) r dr,

taken by Gauss-Legendre quadrature (the integrand is smooth on [0, r_c]).  The field is
evaluated on a G x G grid by an inverse FFT of the coefficients |n| <= n_max; the
coefficients left out are reported as ``truncation`` (largest |phi_hat| on the grid's
outer shell), which must be small for the field to be that of Eq. (gg).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.special import j0

from formats.spectrum import Spectrum

QUADRATURE_NODES = 96


def kernel(r: np.ndarray, cutoff: float) -> np.ndarray:
    """phi(r) = 15/(8 pi r_c^2) (1 - (r/r_c)^4)^2 for r < r_c, else 0 [1/length^2]."""
    x = np.asarray(r, dtype=float) / cutoff
    return np.where(x < 1, 15.0 / (8.0 * np.pi * cutoff**2) * (1 - x**4) ** 2, 0.0)


def kernel_transform(k: np.ndarray, cutoff: float) -> np.ndarray:
    """phi_hat(|k|) by Gauss-Legendre quadrature of the Hankel integral."""
    nodes, weights = np.polynomial.legendre.leggauss(QUADRATURE_NODES)
    r = 0.5 * cutoff * (nodes + 1)
    w = 0.5 * cutoff * weights
    k = np.asarray(k, dtype=float)
    integrand = kernel(r, cutoff) * r * w
    return 2 * np.pi * (j0(np.multiply.outer(k, r)) @ integrand)


@dataclass(frozen=True)
class Fields:
    values: np.ndarray  # (4, G, G) sigma_a at grid points (x_i, y_j) = (i, j) L / G
    grid: np.ndarray  # (G,) coordinates [length]
    cutoff: float
    truncation: float


def coarse_grained_fields(spectrum: Spectrum, cutoff: float, grid_points: int | None = None) -> Fields:
    """sigma_1..4(r) of Eq. (gg) with the paper's kernel of radius ``cutoff``."""
    m = spectrum.n_max
    size = len(spectrum.k)
    g = grid_points or size
    if g < size:
        raise ValueError(f"grid of {g} points is coarser than the {size} wavevectors per axis")
    kx, ky = np.meshgrid(spectrum.k, spectrum.k, indexing="ij")
    phi_hat = kernel_transform(np.hypot(kx, ky), cutoff)
    coefficients = spectrum.values * phi_hat[None]
    # place n = -m..m at FFT positions n mod G, then sum_k c_k e^{i k.x}
    padded = np.zeros((4, g, g), dtype=complex)
    index = np.arange(-m, m + 1) % g
    padded[:, index[:, None], index[None, :]] = coefficients
    values = np.fft.ifft2(padded, axes=(1, 2)).real * g * g
    n = np.arange(-m, m + 1)
    nx, ny = np.meshgrid(n, n, indexing="ij")
    outer = np.rint(np.hypot(nx, ny)) == m
    return Fields(values=values, grid=np.arange(g) * spectrum.box_length / g, cutoff=cutoff,
                  truncation=float(np.max(np.abs(phi_hat[outer]))))
