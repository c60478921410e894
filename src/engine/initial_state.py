"""Seeded random start: bidisperse disks without overlaps in a square periodic cell."""

from __future__ import annotations

import numpy as np

from .cell import PeriodicCell
from .state import DiskState

MAX_TRIES_PER_DISK = 10000


def bidisperse_radii(n_particles: int, radius_small: float, radius_large: float) -> np.ndarray:
    """Half of the disks small, half large (paper Sec. II); particle order alternates."""
    if n_particles < 2:
        raise ValueError(f"n_particles = {n_particles}: need at least 2 disks")
    return np.where(np.arange(n_particles) % 2 == 0, radius_small, radius_large)


def square_cell_side(radii: np.ndarray, packing_fraction: float) -> float:
    """Side L of the square cell in which the disks cover ``packing_fraction`` of the area."""
    return float(np.sqrt(np.pi * np.sum(radii**2) / packing_fraction))


def random_start(n_particles: int, radius_small: float, radius_large: float, packing_fraction: float,
                 seed: int) -> DiskState:
    """Random sequential insertion of non-overlapping disks, at rest, in a square cell.

    Raises ``ValueError`` if the packing fraction is too high for random insertion
    (beyond ~0.5 it jams), naming the value."""
    if not 0.0 < packing_fraction < 0.55:
        raise ValueError(f"initial packing fraction {packing_fraction} is outside (0, 0.55): "
                         "random insertion needs a dilute start")
    rng = np.random.default_rng(seed)
    radii = bidisperse_radii(n_particles, radius_small, radius_large)
    side = square_cell_side(radii, packing_fraction)
    cell_size = 2.0 * radius_large
    ncell = max(1, int(side // cell_size))
    cell_size = side / ncell
    cells: dict[tuple[int, int], list[int]] = {}
    positions = np.zeros((n_particles, 2))
    cell = PeriodicCell.square(side)
    for k in rng.permutation(n_particles):  # random order mixes the two sizes
        for _ in range(MAX_TRIES_PER_DISK):
            trial = rng.uniform(0.0, side, size=2)
            cx, cy = int(trial[0] // cell_size) % ncell, int(trial[1] // cell_size) % ncell
            neighbours = [m for dx in (-1, 0, 1) for dy in (-1, 0, 1)
                          for m in cells.get(((cx + dx) % ncell, (cy + dy) % ncell), ())]
            if neighbours:
                d = cell.minimum_image(positions[neighbours] - trial)
                if np.any(np.hypot(d[:, 0], d[:, 1]) <= radii[neighbours] + radii[k]):
                    continue
            positions[k] = trial
            cells.setdefault((cx, cy), []).append(int(k))
            break
        else:
            raise ValueError(f"could not place disk {k} without overlap at packing fraction "
                             f"{packing_fraction}; use a more dilute start")
    return DiskState(positions=positions, radii=radii, box=(side, side))


def validate_start(state: DiskState) -> None:
    """Refuse a start that the protocol cannot begin from, naming the problem: positions
    outside the cell [0, L_x) x [0, L_y), non-positive radii, or overlapping disks."""
    lengths = np.asarray(state.box, dtype=float)
    if not np.all(np.isfinite(state.positions)):
        raise ValueError("start state: positions contain NaN or infinity")
    if np.any(lengths <= 0):
        raise ValueError(f"start state: box lengths {tuple(lengths)} must be positive")
    if np.any(state.radii <= 0):
        raise ValueError(f"start state: particle {int(np.argmin(state.radii))} has a non-positive radius")
    outside = np.nonzero(np.any((state.positions < 0) | (state.positions >= lengths), axis=1))[0]
    if outside.size:
        k = int(outside[0])
        x, y = (float(v) for v in state.positions[k])
        raise ValueError(f"start state: particle {k} at ({x}, {y}) is outside the cell "
                         f"[0, {lengths[0]}) x [0, {lengths[1]}) ({outside.size} particles outside)")
    pairs = PeriodicCell(state.box).overlapping_pairs(state.positions, state.radii)
    if len(pairs):
        i, j = (int(v) for v in pairs[0])
        d = PeriodicCell(state.box).minimum_image(state.positions[i] - state.positions[j])
        overlap = state.radii[i] + state.radii[j] - float(np.hypot(*d))
        raise ValueError(f"start state: particles {i} and {j} overlap by {overlap:.3g} "
                         f"({len(pairs)} overlapping pairs); the protocol starts from a dilute state without overlaps")
