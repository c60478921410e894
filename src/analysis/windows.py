"""Fit windows relative to the cell, so that one study config serves every N.

* the nu window (C_ring_11 ~ k^-nu, and the torque exponent) is a range of shells,
  round(|n|) = lo..hi with k = 2 pi n / L, optionally capped at a wavenumber k_max (the
  paper's k in [2 pi / L, ~1]: the last shell then grows with L);
* the eta window (V_P ~ R^-eta) is a range of circle radii in units of the cell side L;
* V_P is evaluated at ``n_radii`` radii log-spaced from min(1, lo L) to max(L/4, hi L)
  (lengths in the study's unit, the radii's).

:func:`window_problems` names every key of a bad or empty window before any job runs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

MIN_SHELLS = 2  # a slope needs two shells
MIN_RADII = 3  # and V_P at least three radii inside its window


def shell_window(shells: tuple[int, int], box_length: float) -> tuple[float, float]:
    """[k_lo, k_hi] in 1/length holding exactly the shells lo..hi (k = 2 pi n / L)."""
    lo, hi = shells
    return (2 * math.pi * (lo - 0.5) / box_length, 2 * math.pi * (hi + 0.5) / box_length)


def capped_shells(shells: tuple[int, int], k_max: float | None, box_length: float) -> tuple[int, int]:
    """The shells lo..hi, the last lowered to the largest n with 2 pi n / L <= ``k_max``
    [1/length] (no cap: None); hi may fall below lo, which window_problems names."""
    lo, hi = shells
    if k_max is None:
        return lo, hi
    return lo, min(hi, math.floor(k_max * box_length / (2 * math.pi) + 1e-9))


def radius_window(fraction: tuple[float, float], box_length: float) -> tuple[float, float]:
    """[R_lo, R_hi] in length from R / L."""
    return (fraction[0] * box_length, fraction[1] * box_length)


def variance_radii(window: tuple[float, float], box_length: float, n_radii: int) -> np.ndarray:
    """The radii at which V_P is evaluated: log-spaced from min(1, R_lo) to max(L/4, R_hi)."""
    return np.geomspace(min(1.0, window[0]), max(box_length / 4, window[1]), n_radii)


@dataclass(frozen=True)
class FitWindows:
    nu_shells: tuple[int, int]  # first and last shell of the nu fit (inclusive)
    eta_fraction: tuple[float, float]  # R_lo / L, R_hi / L of the eta fit
    n_radii: int  # radii at which V_P is evaluated
    nu_k_max: float | None = None  # [1/length] cap of the nu window's last shell (None: none)

    def nu_shells_at(self, box_length: float) -> tuple[int, int]:
        return capped_shells(self.nu_shells, self.nu_k_max, box_length)

    def nu_window(self, box_length: float) -> tuple[float, float]:
        return shell_window(self.nu_shells_at(box_length), box_length)

    def eta_window(self, box_length: float) -> tuple[float, float]:
        return radius_window(self.eta_fraction, box_length)

    def radii(self, box_length: float) -> np.ndarray:
        return variance_radii(self.eta_window(box_length), box_length, self.n_radii)


def window_problems(windows: FitWindows, n_max: int, box_length: float) -> list[str]:
    """What is wrong with ``windows`` for spectra up to shell ``n_max`` of a cell of side
    ``box_length`` (empty: nothing), each naming its config key."""
    problems = []
    lo, hi = windows.nu_shells
    if not 1 <= lo <= hi - (MIN_SHELLS - 1):
        problems.append(f"analysis.nu_shells = [{lo}, {hi}]: need 1 <= first shell < last shell")
    if hi > n_max:
        problems.append(f"analysis.nu_shells = [{lo}, {hi}]: the last shell exceeds n_max = {n_max}")
    capped = windows.nu_shells_at(box_length)[1]
    if windows.nu_k_max is not None and lo <= hi - (MIN_SHELLS - 1) and capped < lo + MIN_SHELLS - 1:
        problems.append(f"analysis.nu_k_max = {windows.nu_k_max}: leaves shells {lo}..{capped} at L = "
                        f"{box_length:.3g}; need {MIN_SHELLS} (k_max >= 2 pi {lo + MIN_SHELLS - 1} / L)")
    f_lo, f_hi = windows.eta_fraction
    if not 0 < f_lo < f_hi <= 0.5:
        problems.append(f"analysis.eta_window_fraction = [{f_lo}, {f_hi}]: need 0 < R_lo/L < R_hi/L <= 0.5 "
                        "(a circle must fit in the cell)")
    else:
        radii = windows.radii(box_length)
        r_lo, r_hi = windows.eta_window(box_length)
        inside = int(np.sum((radii >= r_lo) & (radii <= r_hi)))
        if inside < MIN_RADII:
            problems.append(f"analysis.eta_window_fraction = [{f_lo}, {f_hi}]: holds {inside} of the "
                            f"{windows.n_radii} radii (analysis.radii) at L = {box_length:.3g}; need {MIN_RADII}")
    return problems


def estimated_box_length(n_particles: int, radius_small: float, radius_large: float,
                         packing_fraction: float = 0.82) -> float:
    """Cell side of N bidisperse disks (half small) at a typical jammed packing fraction."""
    area = math.pi * n_particles * 0.5 * (radius_small**2 + radius_large**2)
    return math.sqrt(area / packing_fraction)
