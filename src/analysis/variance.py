"""Pressure variance on circles, Eq. (eqvar): V_P(R) = <P(R)^2> - <P(R)>^2 over circle
positions and samples.

P(R) at x is the mean of the (Hardy) pressure field sigma1 over the disk of radius R
centred at x.  With the Fourier coefficients sigma1(k) of Eq. (hardy),

    P_R(x) = sum_k sigma1(k) W(kR) e^{ik.x},   W(u) = 2 J_1(u) / u,

so by Parseval, for the S samples s,

    V_P(R) = (1/S) sum_s sum_{k != 0} |sigma1_s(k)|^2 W(kR)^2  +  Var_s(sigma1_s(0)),

exact but for the wavevectors beyond the computed grid; their share is estimated by
``truncation``: the outermost complete shell's contribution relative to the total, which
bounds the neglected tail when it is small.

The second term, the spread of the samples' mean pressures, is set by the protocol's
target window (P within +-5 %), not by spatial correlations; exponents are fitted to the
first, the fluctuation part V_P^(k!=0).  On a finite periodic grid that part is not a
power law even when C_ring_11 is one: at R ~ L/4 the filter W(kR)^2 passes mostly
wavevectors below the first shell 2 pi / L, which do not exist.  :class:`GridVarianceModel`
is the V_P^(k!=0) that C_ring_11 = k^-nu produces on the very grid and filter of the
data, so that fitting it cancels those finite-size effects.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.special import j1

from .correlations import shell_index


class GridVarianceModel:
    """V_P^(k!=0)(R) of a power law C_ring_11(k) = k^-nu of unit amplitude on the grid
    k = 2 pi n / L, complete shells |n| <= n_max, k = 0 excluded:

        V(R; nu) = (1/L^2) sum_{k != 0} k^-nu W(kR)^2      [C = A <|sigma1|^2>, A = L^2]

    Distinct |k| are summed once with their multiplicity, so one evaluation costs
    n_R x (distinct |n|^2) operations."""

    def __init__(self, box_length: float, n_max: int, radii: np.ndarray):
        n = np.arange(-n_max, n_max + 1)
        nx, ny = np.meshgrid(n, n, indexing="ij")
        squares = (nx**2 + ny**2).ravel()
        squares = squares[(np.rint(np.sqrt(squares)) <= n_max) & (squares > 0)]  # complete shells, k != 0
        unique, counts = np.unique(squares, return_counts=True)
        self.k = 2 * np.pi * np.sqrt(unique) / box_length
        self.multiplicity = counts.astype(float) / box_length**2
        self.radii = np.asarray(radii, dtype=float)
        self.filter2 = disk_filter(self.radii[:, None] * self.k[None, :]) ** 2  # (n_R, distinct k)

    def __call__(self, nu: float, mask: np.ndarray | None = None) -> np.ndarray:
        """V(R; nu) at the model's radii (those selected by ``mask``)."""
        filter2 = self.filter2 if mask is None else self.filter2[mask]
        return filter2 @ (self.multiplicity * self.k ** (-nu))


@dataclass(frozen=True)
class PressureVariance:
    radii: np.ndarray  # (n_R,) circle radii [length]
    variance: np.ndarray  # (n_R,) V_P(R) [(force/length)^2]
    per_sample: np.ndarray  # (S, n_R) sum_{k != 0} |sigma1_s|^2 W^2 of each sample
    mean_pressure: np.ndarray  # (S,) sigma1_s(0), the mean pressure of each sample
    truncation: np.ndarray  # (n_R,) outer-shell share of the k-sum


def disk_filter(u: np.ndarray) -> np.ndarray:
    """W(u) = 2 J1(u)/u, the Fourier transform of the normalised disk indicator; W(0) = 1."""
    out = np.ones_like(u, dtype=float)
    nz = u != 0
    out[nz] = 2.0 * j1(u[nz]) / u[nz]
    return out


def combine(per_sample: np.ndarray, mean_pressure: np.ndarray) -> np.ndarray:
    """V_P(R) from per-sample parts (population variance over samples of the mean)."""
    return per_sample.mean(axis=0) + mean_pressure.var()


def pressure_variance(sigma1: np.ndarray, k: np.ndarray, box_length: float, radii: np.ndarray) -> PressureVariance:
    """V_P(R) from sigma1(k) of S samples, ``sigma1`` (S, M, M) complex."""
    radii = np.asarray(radii, dtype=float)
    if np.any(radii <= 0):
        raise ValueError("circle radii must be positive")
    if 2 * radii.max() > box_length:
        raise ValueError(f"circles of radius {radii.max()} do not fit in the cell of side {box_length}")
    kx, ky = np.meshgrid(k, k, indexing="ij")
    kabs = np.hypot(kx, ky)
    m = (len(k) - 1) // 2
    power = np.abs(sigma1) ** 2  # (S, M, M)
    power[:, m, m] = 0.0
    weights = disk_filter(kabs[None, :, :] * radii[:, None, None]) ** 2  # (n_R, M, M)
    shells = shell_index(k, box_length)
    inside = (shells <= m).astype(float)  # complete shells only, |n| <= n_max
    outer = (shells == m).astype(float)
    per_sample = np.einsum("sxy,rxy->sr", power, weights * inside)
    outer_part = np.einsum("sxy,rxy->r", power, weights * outer) / len(sigma1)
    mean_pressure = sigma1[:, m, m].real
    variance = combine(per_sample, mean_pressure)
    return PressureVariance(radii=radii, variance=variance, per_sample=per_sample,
                            mean_pressure=mean_pressure, truncation=outer_part / variance)
