"""Packing statistics beside the claims: coordination with and without rattlers, sliding
contacts, and the published values a reader compares them with (did the protocol make
sensible packings?).

z = 2 N_c / N counts every disk.  Rattlers are removed iteratively: disks with fewer
than ``d + 1 = 3`` contacts for mu = 0 (a frictionless disk needs three to be held) and
fewer than 2 for mu > 0 (two frictional contacts can hold a disk), as is usual for
disk packings; z_nr = 2 N_c' / N' over the rest.  A contact slides when its
tangential force is at the Coulomb limit, |F_t| >= (1 - 1e-6) mu |F_n|.
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from .packing_checks import contact_components

SLIDING_TOLERANCE = 1e-6  # relative: a capped contact sits at mu F_n to round-off

# Published values at jamming onset (P -> 0), rattlers removed.  The frictionless ones are
# O'Hern et al.'s large-N values for 50:50 bidisperse disks of diameter ratio 1.4, as here.
# The frictional ones are an approximate range for 2D frictional disks made by compression
# (the cited works use other size distributions, protocols and rates, on which phi_J
# depends); this project has not re-read them off those papers' figures, so they are a
# rough guide, not a test.
LITERATURE = {
    "mu = 0": ("φ_J = 0.842, z_J = 4 (isostatic)",
               "O'Hern, Silbert, Liu, Nagel, PRE 68, 011306 (2003)"),
    "mu = 1": ("φ_J ≈ 0.78–0.80, z_J ≈ 3.1–3.3, approximate (z_J → 3 = d + 1 as μ → ∞)",
               "Shundyak, van Hecke, van Saarloos, PRE 75, 010301(R) (2007); "
               "Papanikolaou, O'Hern, Shattuck, PRL 110, 198002 (2013)"),
}


def rattler_mask(contact_i: np.ndarray, contact_j: np.ndarray, n: int, minimum: int) -> np.ndarray:
    """Disks with fewer than ``minimum`` contacts among the non-rattlers, removed until none is left."""
    rattler = np.zeros(n, dtype=bool)
    while True:
        keep = ~(rattler[contact_i] | rattler[contact_j])
        z = np.bincount(contact_i[keep], minlength=n) + np.bincount(contact_j[keep], minlength=n)
        new = ~rattler & (z < minimum)
        if not new.any():
            return rattler
        rattler |= new


def sliding_fraction(branch: np.ndarray, force: np.ndarray, mu: float) -> float:
    """Fraction of contacts at the Coulomb limit (0 for mu = 0)."""
    if mu == 0 or len(force) == 0:
        return 0.0
    f_n, f_t = contact_components(branch, force)
    return float(np.mean(np.abs(f_t) >= (1 - SLIDING_TOLERANCE) * mu * np.abs(f_n)))


def packing_statistics(ds: xr.Dataset) -> dict[str, float]:
    """z, z without rattlers, the rattler fraction and the sliding fraction of a packing file."""
    i, j = ds["contact_i"].values, ds["contact_j"].values
    n = ds.sizes["particle"]
    mu = float(ds.attrs["mu"])
    rattler = rattler_mask(i, j, n, 3 if mu == 0 else 2)
    kept = ~(rattler[i] | rattler[j])
    return {"z": 2.0 * len(i) / n,
            "z_no_rattlers": 2.0 * kept.sum() / max(int((~rattler).sum()), 1),
            "rattler_fraction": float(rattler.mean()),
            "sliding_fraction": sliding_fraction(ds["branch"].values, ds["force"].values, mu)}


def mean_interval(values: np.ndarray, confidence: float) -> tuple[float, float, float]:
    """Mean and its Student-t interval over independent packings."""
    from scipy.stats import t

    values = np.asarray(values, dtype=float)
    mean = float(values.mean())
    if len(values) < 2:
        return mean, float("nan"), float("nan")
    half = float(t.ppf((1 + confidence) / 2, len(values) - 1) * values.std(ddof=1) / np.sqrt(len(values)))
    return mean, mean - half, mean + half
