"""Force chains (Sec. IV.D): the contacts whose force magnitude is at least the mean."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .network import ContactNetwork


@dataclass(frozen=True)
class ForceChains:
    start: np.ndarray  # (n, 2) r_i, inside the cell
    end: np.ndarray  # (n, 2) r_i - r_ij (may lie outside the cell across the boundary)
    magnitude: np.ndarray  # (n,) |F_ij|
    mean_force: float  # <|F_ij|> over all contacts
    fraction: float  # share of contacts drawn


def force_chains(network: ContactNetwork) -> ForceChains:
    """Segments of the contacts with |F_ij| >= <|F_ij|>, ready to draw (lines from
    ``start`` to ``end``, widths in proportion to ``magnitude``)."""
    magnitude = np.hypot(network.force[:, 0], network.force[:, 1])
    mean = float(magnitude.mean())
    strong = magnitude >= mean
    start = network.origin[strong]
    return ForceChains(start=start, end=start - network.branch[strong], magnitude=magnitude[strong],
                       mean_force=mean, fraction=float(strong.mean()))
