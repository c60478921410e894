"""Ensemble stress autocorrelation matrices, Eqs. (fourcarcor), (fourier:radial:corr).

Normalisation.  The per-sample spectra sigma(k) are those of Eq. (hardy), i.e. Fourier
coefficients (1/A) int sigma(r) e^{-ik.r} dr.  The correlation matrix is

    C_ab(k) = A < sigma_a(k) sigma_b(k)^* >_c,

the paper's (1/A) <s_a s_b^*>_c written for the unnormalised transform s = A sigma.  For
stresses with normal (short-ranged) fluctuations C(k) is then independent of the cell
size at fixed k, and C_11(k -> 0) is A times the variance of the mean pressure of a cell.
The cumulant is estimated with the ensemble mean removed and the unbiased 1/(S - 1).

Radial matrix: C_ring(k) = D^k C(k) (D^k)^T, Eq. (fourier:radial:corr), computed from the
radial components of each sample.  Shell averages: over |n| in [s - 1/2, s + 1/2),
s = 1, 2, ... (k = 2 pi |n| / L), of the per-sample contributions, with standard errors
from the spread over samples.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .balance import radial_components


@dataclass(frozen=True)
class CorrelationMatrices:
    """Ensemble correlation matrices of one condition."""

    k: np.ndarray  # (M,) grid wavenumbers
    cartesian: np.ndarray  # (4, 4, M, M) real part of C_ab(k)
    radial: np.ndarray  # (4, 4, M, M) real part of C_ring_ab(k)
    shell_k: np.ndarray  # (n_shell,) mean |k| of each shell
    shell_modes: np.ndarray  # (n_shell,) number of wavevectors in each shell
    cartesian_shell: np.ndarray  # (4, 4, n_shell) shell averages
    cartesian_shell_error: np.ndarray  # (4, 4, n_shell) standard errors over samples
    radial_shell: np.ndarray
    radial_shell_error: np.ndarray
    per_sample_radial_shell: np.ndarray  # (S, 4, 4, n_shell): for bootstrap fits
    n_samples: int
    box_length: float


def shell_index(k: np.ndarray, box_length: float) -> np.ndarray:
    """Shell number round(|n|) of every wavevector of the grid, (M, M); 0 is k = 0."""
    n = k * box_length / (2 * np.pi)
    nx, ny = np.meshgrid(n, n, indexing="ij")
    return np.rint(np.hypot(nx, ny)).astype(int)


def low_k_power(values: np.ndarray, k: np.ndarray, box_length: float, shells: int, first_shell: int = 1) -> float:
    """One sample's A |sigma_1(k)|^2 averaged over the wavevectors of shells
    ``first_shell``..``shells`` (``values``: its (4, M, M) spectrum; no ensemble mean
    removed: a per-sample number, for paired comparisons of the same seed; sigma_1 is the
    same in the Cartesian and radial frames)."""
    index = shell_index(k, box_length)
    low = (index >= first_shell) & (index <= shells)
    return float(box_length**2 * np.mean(np.abs(values[0][low]) ** 2))


def _per_sample_products(values: np.ndarray, area: float) -> np.ndarray:
    """A (s_a - <s_a>)(s_b - <s_b>)^* per sample, real part, (S, 4, 4, M, M), scaled so
    that the sample mean is the unbiased cumulant."""
    s = values.shape[0]
    centred = values - values.mean(axis=0, keepdims=True)
    products = np.einsum("saxy,sbxy->sabxy", centred, np.conj(centred)).real
    return products * (area * s / (s - 1))


def _shell_means(per_sample: np.ndarray, shells: np.ndarray, n_shell: int) -> np.ndarray:
    """Mean over the wavevectors of each shell 1..n_shell, (S, 4, 4, n_shell)."""
    flat = per_sample.reshape(per_sample.shape[:3] + (-1,))
    index = shells.ravel()
    out = np.zeros(per_sample.shape[:3] + (n_shell,))
    for shell in range(1, n_shell + 1):
        out[..., shell - 1] = flat[..., index == shell].mean(axis=-1)
    return out


def correlation_matrices(values: np.ndarray, k: np.ndarray, box_length: float) -> CorrelationMatrices:
    """C and C_ring from the spectra of S samples, ``values`` (S, 4, M, M) complex."""
    if values.ndim != 4 or values.shape[1] != 4 or values.shape[2] != values.shape[3] != len(k):
        raise ValueError(f"spectra must have shape (samples, 4, M, M) with M = {len(k)}, got {values.shape}")
    n_samples = values.shape[0]
    if n_samples < 2:
        raise ValueError(f"an ensemble needs at least 2 samples for a cumulant, got {n_samples}")
    area = box_length**2
    radial_values = np.stack([radial_components(v, k) for v in values])
    cart_samples = _per_sample_products(values, area)
    rad_samples = _per_sample_products(radial_values, area)
    shells = shell_index(k, box_length)
    n_max = (len(k) - 1) // 2
    n_shell = n_max  # complete shells only: |n| <= n_max in every direction
    cart_shell = _shell_means(cart_samples, shells, n_shell)
    rad_shell = _shell_means(rad_samples, shells, n_shell)
    kx, ky = np.meshgrid(k, k, indexing="ij")
    kabs = np.hypot(kx, ky).ravel()
    shell_k = np.array([kabs[shells.ravel() == s].mean() for s in range(1, n_shell + 1)])
    modes = np.array([(shells == s).sum() for s in range(1, n_shell + 1)])
    root = np.sqrt(n_samples)
    return CorrelationMatrices(
        k=k, cartesian=cart_samples.mean(axis=0), radial=rad_samples.mean(axis=0),
        shell_k=shell_k, shell_modes=modes,
        cartesian_shell=cart_shell.mean(axis=0), cartesian_shell_error=cart_shell.std(axis=0, ddof=1) / root,
        radial_shell=rad_shell.mean(axis=0), radial_shell_error=rad_shell.std(axis=0, ddof=1) / root,
        per_sample_radial_shell=rad_shell, n_samples=n_samples, box_length=box_length,
    )


def shell_power(values: np.ndarray, k: np.ndarray, box_length: float) -> np.ndarray:
    """Each sample's term of the shell averages of A <|v(k)|^2>_c for a scalar spectrum
    ``values`` (S, M, M) complex, normalised as C (ensemble mean removed, 1/(S - 1)), over
    the complete shells 1..n_max: (S, n_shell); their mean over samples is the shell
    average."""
    per_sample = _per_sample_products(values[:, None], box_length**2)  # (S, 1, 1, M, M)
    n_shell = (len(k) - 1) // 2
    return _shell_means(per_sample, shell_index(k, box_length), n_shell)[:, 0, 0]


def block_average(shell_matrix: np.ndarray) -> np.ndarray:
    """Average of the 11, 12, 21, 22 entries (the pressure block of Eq. axial3), per shell;
    works on (..., 4, 4, n_shell) arrays."""
    return shell_matrix[..., :2, :2, :].mean(axis=(-3, -2))
