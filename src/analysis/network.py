"""The contact network of one packing, validated, as the analysis needs it."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

from engine.cell import PeriodicCell
from formats.packing import read_packing


class PackingError(ValueError):
    """A packing file cannot be analysed; the message says why."""


@dataclass(frozen=True)
class ContactNetwork:
    """Contacts of a packing in a square periodic cell of side L (paper conventions:
    r_ij = r_i - r_j, minimum image; F_ij = force on i from j)."""

    positions: np.ndarray  # (N, 2) particle positions
    contact_i: np.ndarray  # (Nc,) 0-based
    contact_j: np.ndarray  # (Nc,)
    branch: np.ndarray  # (Nc, 2) r_ij
    force: np.ndarray  # (Nc, 2) F_ij
    box_length: float  # L

    @property
    def area(self) -> float:
        return self.box_length**2

    @property
    def n_contacts(self) -> int:
        return len(self.contact_i)

    @property
    def n_particles(self) -> int:
        return len(self.positions)

    @property
    def origin(self) -> np.ndarray:
        """r_i of each contact, (Nc, 2): the branch runs from r_i to r_i - r_ij."""
        return self.positions[self.contact_i]

    def net_force(self) -> np.ndarray:
        """F_i = sum_j F_ij, (N, 2)."""
        net = np.zeros((self.n_particles, 2))
        np.add.at(net, self.contact_i, self.force)
        np.add.at(net, self.contact_j, -self.force)
        return net


def network_from_dataset(ds: xr.Dataset) -> ContactNetwork:
    """Validate a packing dataset (format of docs/packing-format.md) and extract its network."""
    for name in ("position", "contact_i", "contact_j", "branch", "force"):
        if name not in ds:
            raise PackingError(f"packing has no variable '{name}'")
    for name in ("box_length_x", "box_length_y"):
        if name not in ds.attrs:
            raise PackingError(f"packing has no attribute '{name}'")
    lx, ly = float(ds.attrs["box_length_x"]), float(ds.attrs["box_length_y"])
    if not (lx > 0 and ly > 0):
        raise PackingError(f"box lengths must be positive, got {lx}, {ly}")
    try:
        PeriodicCell((lx, ly)).side("packing")  # the one square-cell check (engine.cell)
    except ValueError as error:
        raise PackingError(f"{error}; the spectra need k = 2 pi n / L") from None
    positions = np.asarray(ds["position"].values, dtype=float)
    i = np.asarray(ds["contact_i"].values)
    j = np.asarray(ds["contact_j"].values)
    branch = np.asarray(ds["branch"].values, dtype=float)
    force = np.asarray(ds["force"].values, dtype=float)
    n = len(positions)
    nc = len(i)
    if nc == 0:
        raise PackingError("packing has no contacts")
    if not (len(j) == nc and branch.shape == (nc, 2) and force.shape == (nc, 2)):
        raise PackingError(f"contact arrays disagree in length: contact_i {nc}, contact_j {len(j)}, "
                           f"branch {branch.shape}, force {force.shape}")
    for name, idx in (("contact_i", i), ("contact_j", j)):
        if not np.issubdtype(idx.dtype, np.integer):
            raise PackingError(f"{name} must hold integers, not {idx.dtype}")
        if idx.min() < 0 or idx.max() >= n:
            raise PackingError(f"{name} has indices outside [0, {n}): min {idx.min()}, max {idx.max()}")
    for name, values in (("position", positions), ("branch", branch), ("force", force)):
        if not np.all(np.isfinite(values)):
            bad = int(np.argwhere(~np.isfinite(values))[0][0])
            raise PackingError(f"{name} has NaN or infinite values (first at index {bad})")
    outside = np.any((positions < 0) | (positions >= lx), axis=1)
    if outside.any():
        raise PackingError(f"{int(outside.sum())} positions lie outside the cell [0, {lx}) (first: particle "
                           f"{int(np.argmax(outside))}); box and positions do not match")
    # the branch must be the minimum image of r_i - r_j in this cell
    d = PeriodicCell.square(lx).minimum_image(positions[i] - positions[j])
    mismatch = np.max(np.abs(d - branch))
    if mismatch > 1e-8 * lx:
        raise PackingError(f"branch vectors differ from the minimum image of r_i - r_j by up to {mismatch:.3g}; "
                           "box, positions and contacts do not match")
    return ContactNetwork(positions=positions, contact_i=i.astype(np.int64), contact_j=j.astype(np.int64),
                          branch=branch, force=force, box_length=lx)


def load_network(path: Path) -> ContactNetwork:
    """The contact network of a packing file."""
    return network_from_dataset(read_packing(path))
