"""Two ways to get an apparent anomaly without one: residual forces, and the spread of the
samples' pressures.

**Residual forces.**  By Eq. (div), i k_b sigma_ab(k) = f_a(k) = (1/A) sum_i F_i^a e^{-ik.r_i}.
In the radial frame of k (Eq. stress:radial) this fixes sigma_kk = -i (k^.f)/k, and since
sigma_ring_1 - sigma_ring_2 = -sigma_kk, the balance violation of Eq. (mech) is

    d(k) = sigma_ring_1 - sigma_ring_2 = i (k^.f(k)) / k.

Write sigma_ring_1 = s + d/2 and sigma_ring_2 = s - d/2.  Then, with C = A <.>_c,

    C_ring_11 = A<|s|^2> + A Re<s d*> + A<|d|^2>/4,
    block     = (C_11 + C_12 + C_21 + C_22)/4 = A<|s|^2>,
    C_11 - C_12 = A Re<s d*> + A<|d|^2>/2,

so the pressure block of Eq. (axial3) does not see the residual forces at all, while
C_ring_11 carries the longitudinal part C_11 - block = A Re<s d*> + A<|d|^2>/4, whose
square term A<|d|^2>/4 = A<|k^.f|^2>/(4 k^2) grows as 1/k^2 for uncorrelated residual
forces (~ rho <|F_i|^2> / (8 k^2)): a k^-2 divergence with no anomaly.

**The spread of the samples' pressures.**  V_P(R) of Eq. (eqvar) holds the k = 0 term
Var_s sigma_1,s(0), which does not fall with R: a floor under V_P, which flattens its log
slope.  :func:`pressure_spread_for_eta` is the relative spread of P that would bring the
paper's estimator, the log slope of V_P, to a given eta on a given window.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from .fits import log_slope


def longitudinal_amplitude(net_force: np.ndarray, k: np.ndarray) -> np.ndarray:
    """d(k) = i (k^.f(k)) / k [force/length] of one sample, (M, M) complex, from the
    right-hand side of Eq. (div), ``net_force`` (2, M, M), on the grid ``k`` (M,) of its
    own cell; 0 at k = 0."""
    kx, ky = np.meshgrid(k, k, indexing="ij")
    kabs = np.hypot(kx, ky)
    along = kx * net_force[0] + ky * net_force[1]  # |k| (k^.f)
    out = np.zeros_like(along)
    nonzero = kabs > 0
    out[nonzero] = 1j * along[nonzero] / kabs[nonzero] ** 2
    return out


def eta_with_floor(radii: np.ndarray, fluctuation: np.ndarray, floor: float) -> float:
    """The paper's estimator, -d log V_P / d log R, of ``fluctuation(R) + floor``
    (``radii`` and ``fluctuation`` restricted to the fit window)."""
    return -log_slope(radii, fluctuation + floor)


def pressure_spread_for_eta(radii: np.ndarray, fluctuation: np.ndarray, mean_pressure: float,
                            eta: float = 1.0) -> float:
    """The relative spread s of the samples' mean pressures [1] whose k = 0 term
    (s P)^2, added to V_P's fluctuation part over the fit window (``radii``,
    ``fluctuation``), makes the log slope eta: 0 if the fluctuation part alone is already
    at or below ``eta``; NaN if V_P is not positive, eta is not, or no floor reaches it.
    For a V_P that falls with R the floor only flattens the slope, so the solution is
    unique; on noisy data brentq returns one crossing."""
    if np.any(fluctuation <= 0) or not mean_pressure > 0 or not eta > 0:
        return float("nan")
    if eta_with_floor(radii, fluctuation, 0.0) <= eta:
        return 0.0
    high = float(fluctuation.max())
    for _ in range(60):  # a floor of 4^60 times V_P flattens any slope far below a positive eta
        if eta_with_floor(radii, fluctuation, high) < eta:
            break
        high *= 4.0
    else:
        return float("nan")
    floor = brentq(lambda c: eta_with_floor(radii, fluctuation, c) - eta, 0.0, high, xtol=1e-14 * high, rtol=1e-12)
    return float(np.sqrt(floor) / mean_pressure)
