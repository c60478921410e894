"""Real-space transforms of isotropic spectra, Eqs. (transforms), (inverse:d), (inverse:explicit).

    f^(m)(r) = (1/2 pi) int_0^inf dk k f(k) J_m(k r),     m = 0, 2, 4,

which for m = 0 is the inverse 2D Fourier transform of f(k).  For power laws the
transform is known in closed form: by Eq. (inverse:d), f^(m)(r) = (2 pi)^m r^m
F_{2m+2}^{-1}[f(k)/k^m], and by Eq. (inverse:explicit) F_d^{-1}[k^s] = c_{d,s} / r^{d+s},

    c_{d,s} = 2^s Gamma((d + s)/2) / (pi^(d/2) Gamma(-s/2)),

so that k^s maps to (2 pi)^m c_{2m+2, s-m} / r^{2+s}.

:func:`transform_tabulated` applies the transform to a spectrum known at discrete k
(shell averages): the integrand k f(k) is interpolated by a cubic spline in k on
[0, k_max] (with f(0) extrapolated from the first points) and integrated against J_m
with Gauss-Legendre quadrature on each interval; the spectrum is taken as zero beyond
k_max, which limits the result to r >> 1/k_max (the caller chooses the r range).
"""

from __future__ import annotations

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.special import gamma, jv

NODES_PER_INTERVAL = 16


def riesz_constant(d: int, s: float) -> float:
    """c_{d,s} of Eq. (inverse:explicit); defined for s > -d, s not in {0, 2, 4, ...}."""
    if s <= -d:
        raise ValueError(f"c_(d,s) needs s > -d (got d = {d}, s = {s})")
    if s >= 0 and float(s).is_integer() and int(s) % 2 == 0:
        raise ValueError(f"c_(d,s) is not defined for s = {s} (a polynomial: a distribution at r = 0)")
    return float(2.0**s * gamma((d + s) / 2) / (np.pi ** (d / 2) * gamma(-s / 2)))


def power_law_transform(s: float, m: int, r: np.ndarray) -> np.ndarray:
    """f^(m)(r) of f(k) = k^s, from Eqs. (inverse:d) and (inverse:explicit)."""
    return (2 * np.pi) ** m * riesz_constant(2 * m + 2, s - m) * np.asarray(r, dtype=float) ** (-(2 + s))


def transform_function(f, m: int, r: np.ndarray, k_max: float, intervals: int = 4000) -> np.ndarray:
    """f^(m)(r) of a callable f(k) supported (or negligible) beyond k_max.

    Uniform intervals, with the first one split geometrically towards k = 0, where
    power laws k^s make the integrand singular."""
    uniform = np.linspace(0.0, k_max, intervals + 1)
    graded = uniform[1] * 2.0 ** -np.arange(40, 0, -1)
    edges = np.concatenate([[0.0], graded, uniform[1:]])
    nodes, weights = np.polynomial.legendre.leggauss(NODES_PER_INTERVAL)
    half = 0.5 * np.diff(edges)
    k = (0.5 * (edges[:-1] + edges[1:]))[:, None] + half[:, None] * nodes[None, :]
    w = half[:, None] * weights[None, :]
    k, w = k.ravel(), w.ravel()
    integrand = k * f(k) * w
    r = np.atleast_1d(np.asarray(r, dtype=float))
    return jv(m, np.multiply.outer(r, k)) @ integrand / (2 * np.pi)


def transform_tabulated(k: np.ndarray, values: np.ndarray, m: int, r: np.ndarray,
                        intervals_per_point: int = 8) -> np.ndarray:
    """f^(m)(r) of a spectrum tabulated at increasing k > 0 (e.g. shell averages)."""
    k = np.asarray(k, dtype=float)
    values = np.asarray(values, dtype=float)
    if k.ndim != 1 or len(k) < 4 or np.any(np.diff(k) <= 0) or k[0] <= 0:
        raise ValueError("tabulated spectrum needs at least 4 increasing wavenumbers > 0")
    f0 = values[0] + (values[0] - values[1]) * k[0] / (k[1] - k[0])  # linear extrapolation to k = 0
    spline = CubicSpline(np.concatenate([[0.0], k]), np.concatenate([[0.0], k * values]))
    k_max = float(k[-1])

    def f(q):
        return np.where(q > 0, spline(q) / np.where(q > 0, q, 1.0), f0)

    return transform_function(f, m, r, k_max, intervals=intervals_per_point * len(k))
