"""The periodic cell [0, L_x) x [0, L_y): one type for the engine and the analysis
(plain NumPy, below the LAMMPS layer).  Minimum image, wrapping, and the pairs of disks
within reach of each other, so that none of these is written twice."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree


@dataclass(frozen=True)
class PeriodicCell:
    """A periodic rectangular cell of sides ``lengths`` = (L_x, L_y) [length]."""

    lengths: tuple[float, float]

    @classmethod
    def square(cls, side: float) -> PeriodicCell:
        return cls((float(side), float(side)))

    @property
    def area(self) -> float:
        return float(self.lengths[0] * self.lengths[1])

    def side(self, where: str = "cell") -> float:
        """L of a square cell; a cell that is not square is refused, naming ``where``."""
        lx, ly = self.lengths
        if abs(lx - ly) > 1e-9 * max(lx, ly):
            raise ValueError(f"{where}: cell {lx} x {ly} is not square")
        return float(lx)

    def minimum_image(self, d: np.ndarray) -> np.ndarray:
        """Separations (..., 2) mapped into [-L/2, L/2] of each side."""
        lengths = np.asarray(self.lengths, dtype=float)
        return d - lengths * np.round(d / lengths)

    def wrap(self, positions: np.ndarray) -> np.ndarray:
        """Positions (N, 2) mapped into [0, L) (np.mod can round up to L: that is 0)."""
        lengths = np.asarray(self.lengths, dtype=float)
        wrapped = np.mod(positions, lengths)
        wrapped[wrapped >= lengths] = 0.0
        return wrapped

    def overlapping_pairs(self, positions: np.ndarray, radii: np.ndarray, gap: float = 0.0) -> np.ndarray:
        """Pairs (i, j), i < j, sorted, with |r_ij| < (1 + gap)(R_i + R_j) (minimum image),
        as an (nc, 2) int64 array; gap = 0: the overlapping disks."""
        lengths = np.asarray(self.lengths, dtype=float)
        tree = cKDTree(self.wrap(positions), boxsize=lengths)
        candidates = tree.query_pairs(2.0 * (1.0 + gap) * float(radii.max()), output_type="ndarray")
        if candidates.size == 0:
            return np.zeros((0, 2), dtype=np.int64)
        i, j = candidates[:, 0], candidates[:, 1]
        d = self.minimum_image(positions[i] - positions[j])
        reach = (radii[i] + radii[j]) if gap == 0.0 else (1.0 + gap) * (radii[i] + radii[j])
        touching = np.einsum("ij,ij->i", d, d) < reach**2
        pairs = np.sort(candidates[touching], axis=1)
        order = np.lexsort((pairs[:, 1], pairs[:, 0]))
        return pairs[order].astype(np.int64)
