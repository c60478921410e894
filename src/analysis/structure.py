"""The structure of the dilute phase along the compression: where do the anomalous
correlations form?  (Paper Sec. IV.D: they are said to build up while the dilute system
is compressed, before jamming.)

For the N disk centres r_j of a state saved along the compression (the packing file's
``structure`` dimension) and of the final packing, in a square periodic cell of side L,
at k = 2 pi n / L (n a pair of integers):

    S(k)   = |sum_j e^{-ik.r_j}|^2 / N                     density structure factor
    S_z(k) = |sum_j (z_j - <z>) e^{-ik.r_j}|^2 / N          neighbour-number fluctuations

with z_j the number of near contacts of disk j: disks i whose gap |r_ij| - R_i - R_j
(minimum image) is below ``gap`` (R_i + R_j).  A relaxed dilute state is at rest with no
overlaps (P = 0), so its contact network is empty; the near contacts are the network it
is about to form (gap 0 counts only the overlaps, the contacts of a jammed packing).  Both are averaged over the shells
round(|n|) = 1 .. n_shell of the stress spectra (``analysis.correlations.shell_index``).
An ideal gas has S = 1 at every k.  S of the disk centres compares conditions at the
same packing fraction (excess long-wavelength density fluctuations: a larger low-k S);
it is not the hyperuniformity measure of a bidisperse packing (that is the spectral
density of the volume fraction, Zachary, Jiao & Torquato, PRL 106, 178001 (2011)).

``python -m analysis.structure packings... --out F.nc --n-shell M --gap G`` writes one file per
condition and size, dimensions (seed, state, shell): the saved states in order, then
``jammed`` (the final packing).  A state that some packings never reached (a requested
fraction above their jamming point) is NaN in theirs.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import xarray as xr

from engine.cell import PeriodicCell
from formats.netcdf import netcdf_global_attributes, write_atomically
from formats.packing import read_packing, read_structure
from formats.structure import structure_file_dataset

from .cli import refuse, run_and_report, writable_output
from .correlations import shell_index

JAMMED = "jammed"  # the label of the final packing among the states


def square_side(box: tuple[float, float], where: str) -> float:
    """The side of a square cell (the spectra's grid assumes one)."""
    return PeriodicCell(box).side(where)


def contact_numbers(positions: np.ndarray, radii: np.ndarray, box_length: float, gap: float = 0.0) -> np.ndarray:
    """z_j: the disks i with |r_ij| < (1 + gap)(R_i + R_j) (minimum image), (N,) int;
    gap = 0: the overlapping ones."""
    pairs = PeriodicCell.square(box_length).overlapping_pairs(positions, radii, gap)
    return np.bincount(pairs.ravel(), minlength=len(radii))


def shell_structure_factor(positions: np.ndarray, box_length: float, n_shell: int,
                           weights: np.ndarray | None = None) -> np.ndarray:
    """|sum_j w_j e^{-ik.r_j}|^2 / N averaged over the shells 1 .. n_shell (w_j = 1: S(k))."""
    n = np.arange(-n_shell, n_shell + 1)
    k = 2.0 * np.pi * n / box_length
    w = np.ones(len(positions)) if weights is None else np.asarray(weights, dtype=float)
    phase_x = np.exp(-1j * np.outer(k, positions[:, 0]))  # (M, N)
    phase_y = np.exp(-1j * np.outer(k, positions[:, 1]))
    density = (phase_x * w) @ phase_y.T  # rho(k_x, k_y), (M, M)
    power = np.abs(density) ** 2 / len(positions)
    shells = shell_index(k, box_length)
    return np.array([power[shells == s].mean() for s in range(1, n_shell + 1)])


def state_structure(positions: np.ndarray, radii: np.ndarray, box_length: float, n_shell: int,
                    gap: float) -> dict:
    """S(k) and S_z(k) on the shells, the mean near-contact number <z> and the fraction of
    disks with a near contact, of one state."""
    z = contact_numbers(positions, radii, box_length, gap)
    return {"S_density": shell_structure_factor(positions, box_length, n_shell),
            "S_neighbours": shell_structure_factor(positions, box_length, n_shell, weights=z - z.mean()),
            "mean_neighbours": float(z.mean()), "touching_fraction": float(np.mean(z > 0))}


def state_label(target: float) -> str:
    """The label of the state saved for a requested packing fraction."""
    return f"phi>={target:g}"


def packing_states(ds: xr.Dataset, where: str) -> list[tuple[str, float, float, float, float, np.ndarray]]:
    """(label, target phi, phi, P, L, positions) of the saved states, then of the final packing."""
    states = [(state_label(s.target_packing_fraction), s.target_packing_fraction, s.packing_fraction, s.pressure,
               square_side(s.box, where), s.positions) for s in read_structure(ds)]
    final_box = (float(ds.attrs["box_length_x"]), float(ds.attrs["box_length_y"]))
    states.append((JAMMED, float("nan"), float(ds.attrs["packing_fraction"]), float(ds.attrs["pressure"]),
                   square_side(final_box, where), ds["position"].values))
    return states


def low_k_mean(values: np.ndarray, first: int, last: int) -> np.ndarray:
    """Mean over the shells ``first`` .. ``last`` (1-based, the last axis)."""
    return values[..., first - 1:last].mean(axis=-1)


def last_dilute_state(ds: xr.Dataset) -> int | None:
    """Index of the last saved state that every packing reached unjammed (P at most the
    jamming pressure): the dilute phase before jamming; None if there is none."""
    pressure = ds["pressure"].values  # (seed, state); NaN where not reached
    dilute = [i for i, state in enumerate(ds["state"].values)
              if state != JAMMED and np.all(pressure[:, i] <= ds.attrs["jamming_pressure"])]
    return dilute[-1] if dilute else None


def low_k_log_by_seed(ds: xr.Dataset, state: int, first: int, last: int) -> dict[int, tuple[float, float]]:
    """{seed: (ln of the mean S(k) over shells first..last, phi)} at one saved state."""
    values = low_k_mean(ds["S_density"].values[:, state, :], first, last)
    phi = ds["packing_fraction"].values[:, state]
    return {int(seed): (float(np.log(v)), float(f)) for seed, v, f in zip(ds["seed"].values, values, phi, strict=True)}


def structure_dataset(packings: list[tuple[str, xr.Dataset]], n_shell: int, gap: float) -> xr.Dataset:
    """S(k), S_z(k), <z> and the fraction with a near contact per (seed, state, shell) for
    the packings of one condition and size; a state a packing did not save is NaN in it."""
    if n_shell < 1:
        raise ValueError(f"n_shell = {n_shell} must be >= 1")
    if gap < 0:
        raise ValueError(f"gap = {gap} must be >= 0")
    per_packing = [(where, ds, {state[0]: state for state in packing_states(ds, where)}) for where, ds in packings]
    targets = sorted({s[1] for _, _, states in per_packing for s in states.values() if s[0] != JAMMED})
    labels = [state_label(t) for t in targets] + [JAMMED]
    empty = {"S_density": np.full(n_shell, np.nan), "S_neighbours": np.full(n_shell, np.nan),
             "mean_neighbours": np.nan, "touching_fraction": np.nan, "packing_fraction": np.nan, "pressure": np.nan,
             "box_length": np.nan}
    rows = []
    for _, ds, states in per_packing:
        radii = ds["radius"].values
        row = []
        for label in labels:
            if label not in states:
                row.append(empty)
                continue
            _, _, phi, p, length, positions = states[label]
            row.append(state_structure(positions, radii, length, n_shell, gap)
                       | {"packing_fraction": phi, "pressure": p, "box_length": length})
        rows.append(row)
    targets = targets + [float("nan")]
    first = packings[0][1]

    def stacked(name):
        return np.array([[state[name] for state in row] for row in rows])

    values = {name: stacked(name) for name in ("S_density", "S_neighbours", "mean_neighbours", "touching_fraction",
                                               "packing_fraction", "pressure", "box_length")}
    coordinates = {"seed": [int(ds.attrs["seed"]) for _, ds in packings], "state": labels,
                   "target_packing_fraction": np.array(targets), "shell": np.arange(1, n_shell + 1)}
    attrs = netcdf_global_attributes("Structure along the compression (S(k), contact-number spectrum)",
                                     "analysis.structure", f"{len(packings)} packings")
    attrs |= {name: first.attrs[name] for name in ("mu", "model", "protocol", "n_particles")}
    attrs["near_contact_gap"] = float(gap)
    attrs["jamming_pressure"] = float(first.attrs["engine_jamming_pressure"])
    return structure_file_dataset(values, coordinates, attrs)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("packings", type=Path, nargs="+")
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--n-shell", type=int, required=True, help="shells 1 .. n_shell of k = 2 pi n / L")
    parser.add_argument("--gap", type=float, required=True,
                        help="near contact: |r_ij| - R_i - R_j below gap (R_i + R_j)")
    args = parser.parse_args(argv)
    problems = [f"packing {path}: no such file" for path in args.packings if not path.is_file()]
    if args.n_shell < 1:
        problems.append(f"--n-shell {args.n_shell}: must be at least 1")
    if not args.gap >= 0:
        problems.append(f"--gap {args.gap:g}: must be >= 0")
    refuse(parser, problems or writable_output("--out", args.out))  # the output folder made only if all is well

    def step() -> str:
        result = structure_dataset([(str(path), read_packing(path)) for path in args.packings], args.n_shell,
                                   args.gap)
        write_atomically(result, args.out)
        return f"{result.sizes['seed']} packings, states {list(result['state'].values)}"

    return run_and_report(args.out, step)


if __name__ == "__main__":
    sys.exit(main())
